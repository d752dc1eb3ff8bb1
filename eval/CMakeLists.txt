s2sim_library(eval
  SOURCES
    src/closed_loop_runner.cpp
    src/fill_run_folder.cpp
    src/open_loop_runner.cpp
    src/open_loop_scene.cpp
    src/policy_setup.cpp
    src/progress_meter.cpp
    src/rescore.cpp
    src/rescore_checks.cpp
    src/run_folder.cpp
    src/run_folder_safety.cpp
    src/run_journal.cpp
    src/run_log.cpp
    src/run_merge.cpp
    src/run_tables.cpp
    src/run_trajectories.cpp
    src/scene_map_table.cpp
    src/scene_result_json.cpp
    src/score_table.cpp
    src/sensor_setup.cpp
    src/shard.cpp
    src/unexpected_exit_guard.cpp
  PUBLIC_DEPS s2sim_closed_loop s2sim_policy s2sim_scenarios s2sim_scoring s2sim_sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads TBB::tbb spdlog::spdlog)
s2sim_unity_build(s2sim_eval)
