s2sim_library(eval
  SOURCES
    src/run_folder.cpp
    src/run_merge.cpp
    src/run_trajectories.cpp
  PUBLIC_DEPS s2sim_policy s2sim_scenarios s2sim_scoring s2sim_sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
