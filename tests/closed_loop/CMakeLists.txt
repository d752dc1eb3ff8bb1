s2sim_test(test_closed_loop
  SOURCES
    episode_runner_test.cpp
    agents_test.cpp
    episode_scores_test.cpp
  LIBS s2sim_closed_loop)
