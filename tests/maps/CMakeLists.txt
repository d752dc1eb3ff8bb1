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

# Imports the real-world LuST crop and the bundled maps: with smoothed lanes ~25 s in Release
# (was ~8 s; ~3x that under ASan), so it runs only in the Release pass.
s2sim_test(test_maps_coverage
  SOURCES
    lust_coverage_test.cpp
  LIBS s2sim_maps
  LABELS slow)

# Coverage reasons on hand-made maps (each well under a second): in both passes.
s2sim_test(test_maps_coverage_reason
  SOURCES
    coverage_reason_test.cpp
  LIBS s2sim_maps)

# The second real city, West Oakland (~2 s CPU in Release, far more under ASan).
s2sim_test(test_maps_osm_city
  SOURCES
    osm_city_coverage_test.cpp
  LIBS s2sim_maps
  LABELS slow)
