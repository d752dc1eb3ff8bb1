s2sim_library(scenarios
  SOURCES
    src/demand.cpp
    src/driving_command.cpp
    src/sample_channels.cpp
    src/scene.cpp
    src/episode_codec.cpp
    src/episode_generation.cpp
    src/episode_log.cpp
    src/episode_store.cpp
    src/grid_stream.cpp
    src/scene_codec.cpp
    src/scene_json.cpp
    src/scene_mining.cpp
    src/scene_sequence.cpp
    src/scene_store.cpp
    src/sumo_conversion.cpp
    src/sumo_session.cpp
    src/split_definition.cpp
    src/sqlite_file.cpp
    src/split_store.cpp
    src/split_generation.cpp
    src/traffic_run.cpp
  PUBLIC_DEPS s2sim_maps s2sim_sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json SQLite::SQLite3 ZLIB::ZLIB
               SUMO::libsumocpp yaml-cpp)
# Default location of splits, maps and scene stores when $S2SIM_ROOT is not set.
target_compile_definitions(s2sim_scenarios PRIVATE S2SIM_SOURCE_ROOT="${CMAKE_SOURCE_DIR}")
