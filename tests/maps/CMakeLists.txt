s2sim_test(test_maps
  SOURCES
    centreline_test.cpp
    lane_graph_test.cpp
    lane_smoothing_test.cpp
    map_input_limits_test.cpp
    map_store_test.cpp
    polygon_index_test.cpp
    sumo_import_test.cpp
  LIBS s2sim_maps ZLIB::ZLIB)

# Imports the real-world LuST crop (~8 s in Release, ~100 s under ASan) and the bundled maps.
s2sim_test(test_maps_coverage
  SOURCES
    coverage_reason_test.cpp
    lust_coverage_test.cpp
  LIBS s2sim_maps)

# The second real city, West Oakland (~2 s CPU in Release, far more under ASan).
s2sim_test(test_maps_osm_city
  SOURCES
    osm_city_coverage_test.cpp
  LIBS s2sim_maps
  LABELS slow)
