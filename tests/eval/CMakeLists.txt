# The run folder (journal, resume, tables), the open-loop mode, shards.
s2sim_test(test_eval
  SOURCES
    fill_run_folder_test.cpp
    open_loop_test.cpp
    score_table_test.cpp
    shard_test.cpp
    ../scenarios/test_scenes.cpp
  LIBS s2sim_eval)
add_dependencies(test_eval example_constant_velocity misbehaving)
