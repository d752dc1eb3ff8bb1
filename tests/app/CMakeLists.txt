# End-to-end tests of the s2sim command-line tool: they run the built binary.
s2sim_test(test_app
  SOURCES
    score_command_test.cpp
    score_folder_cli_test.cpp
    map_command_test.cpp
    simulate_command_test.cpp
  LIBS s2sim_sim nlohmann_json::nlohmann_json
  LABELS e2e)
add_dependencies(test_app s2sim)

s2sim_test(test_app_scenes
  SOURCES
    scenes_cli_test.cpp
  LIBS s2sim_scenarios)
target_compile_definitions(test_app_scenes PRIVATE S2SIM_BINARY="$<TARGET_FILE:s2sim>")
add_dependencies(test_app_scenes s2sim)

s2sim_test(test_app_score_split
  SOURCES
    score_split_cli_test.cpp
  LIBS s2sim_scenarios nlohmann_json::nlohmann_json
  LABELS e2e)
target_compile_definitions(test_app_score_split PRIVATE S2SIM_BINARY="$<TARGET_FILE:s2sim>")
add_dependencies(test_app_score_split s2sim)

# Every scene of a small split on the four bundled maps and LuST exported and scored back.
s2sim_test(test_app_export_every_map
  SOURCES
    export_case_every_map_cli_test.cpp
  LIBS s2sim_scoring s2sim_scenarios nlohmann_json::nlohmann_json
  LABELS slow)
add_dependencies(test_app_export_every_map s2sim)

s2sim_test(test_app_eval
  SOURCES
    eval_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS e2e)
target_compile_definitions(test_app_eval PRIVATE S2SIM_BINARY="$<TARGET_FILE:s2sim>"
  S2SIM_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(test_app_eval s2sim misbehaving)

s2sim_test(test_app_render
  SOURCES
    render_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  LABELS e2e)
target_compile_definitions(test_app_render PRIVATE
  S2SIM_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(test_app_render s2sim sensor_probe)

# Remote policies end to end: a Python server s2sim starts, kills, restarts; --isolate.
s2sim_test(test_app_remote_eval
  SOURCES
    remote_eval_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  LABELS e2e)
target_compile_definitions(test_app_remote_eval PRIVATE
  S2SIM_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(test_app_remote_eval s2sim misbehaving crashing_policy)
if(S2SIM_WITH_TORCH)
  add_dependencies(test_app_remote_eval torchscript_policy)
endif()

# Sharded runs merged (`eval --shard`, `merge`) and `mpirun -np 2 s2sim eval --mpi`.
s2sim_test(test_app_shard_merge
  SOURCES
    shard_merge_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS e2e)
add_dependencies(test_app_shard_merge s2sim)

# What eval and scenes generate must not destroy or trust; a broken map and a plugin's exit().
s2sim_test(test_app_run_folder_safety
  SOURCES
    run_folder_safety_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS e2e)
target_compile_definitions(test_app_run_folder_safety PRIVATE
  S2SIM_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(test_app_run_folder_safety s2sim crashing_policy)

# Bad input and safety of the CLI: -o on devices and links, a full stdout, option ranges,
# rescore's checks, raw library errors as exit 2.
s2sim_test(test_app_cli_safety
  SOURCES
    cli_safety_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS e2e)
add_dependencies(test_app_cli_safety s2sim)

# `dataset export` on a generated 6-scene split, read back by the Python trainer's dataset.
# Slow: each test generates the split (about 5 s under load) before its few-second export.
s2sim_test(test_app_dataset
  SOURCES
    dataset_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS slow)
add_dependencies(test_app_dataset s2sim)

# `scenes episodes` on a one-log split (two SUMO runs of a 40 s log; ~5 s under load).
s2sim_test(test_app_episodes
  SOURCES
    episodes_cli_test.cpp
  LIBS s2sim_scenarios
  LABELS slow)
target_compile_definitions(test_app_episodes PRIVATE S2SIM_BINARY="$<TARGET_FILE:s2sim>")
add_dependencies(test_app_episodes s2sim)
