s2sim_test(test_scenarios
  SOURCES
    demand_test.cpp
    driving_command_test.cpp
    episode_store_test.cpp
    scene_codec_test.cpp
    scene_input_checks_test.cpp
    scene_json_test.cpp
    scene_store_test.cpp
    scene_test.cpp
    sumo_conversion_test.cpp
    test_scenes.cpp
  LIBS s2sim_scenarios SQLite::SQLite3)

s2sim_test(test_scenarios_sumo
  SOURCES
    lsan_suppressions.cpp
    lust_scenes_test.cpp
    scripted_run_test.cpp
    split_generation_test.cpp
    sublane_test.cpp
    sumo_session_test.cpp
    test_scenes.cpp
  LIBS s2sim_scenarios)

# Re-simulated episode logs of a tiny split (several SUMO runs of a 40 s log).
s2sim_test(test_scenarios_episodes
  SOURCES
    episode_generation_test.cpp
    lsan_suppressions.cpp
    test_scenes.cpp
  LIBS s2sim_scenarios)

# `scenes import` and `map info` on hostile input, through the real binary.
s2sim_test(test_scenarios_input_cli
  SOURCES
    scene_input_cli_test.cpp
    test_scenes.cpp
  LIBS s2sim_scenarios SQLite::SQLite3 nlohmann_json::nlohmann_json)
add_dependencies(test_scenarios_input_cli s2sim)
