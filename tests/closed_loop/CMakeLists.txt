s2sim_test(test_closed_loop
  SOURCES
    episode_runner_test.cpp
    agents_test.cpp
    episode_scores_test.cpp
    reference_episode_cache_test.cpp
  LIBS s2sim_closed_loop)

# SUMO in-process (libsumo): its own suite, one process.
s2sim_test(test_closed_loop_sumo
  SOURCES
    sumo_agents_test.cpp
    ../scenarios/lsan_suppressions.cpp
  LIBS s2sim_closed_loop)
