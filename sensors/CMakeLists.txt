# Camera rigs, the CPU rasteriser, LiDAR, BEV rasters and learning targets.
# Sources are globbed so that each file of the library stays one job without touching this file.
file(GLOB sensors_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
s2sim_library(sensors
  SOURCES ${sensors_sources}
  PUBLIC_DEPS s2sim_scenarios s2sim_maps s2sim_sim
  PRIVATE_DEPS ${OpenCV_LIBS} yaml-cpp TBB::tbb ZLIB::ZLIB nlohmann_json::nlohmann_json)
target_compile_definitions(s2sim_sensors PRIVATE
  S2SIM_SENSORS_RIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rigs")
