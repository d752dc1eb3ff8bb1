s2sim_library(closed_loop
  SOURCES
    src/episode.cpp
    src/episode_runner.cpp
    src/episode_scores.cpp
    src/episode_view.cpp
    src/idm_agents.cpp
    src/log_agents.cpp
    src/reference_episode_cache.cpp
    src/sumo_agent_pool.cpp
    src/sumo_agents.cpp
  PUBLIC_DEPS s2sim_policy s2sim_scoring s2sim_sensors s2sim_scenarios s2sim_maps s2sim_sim)
