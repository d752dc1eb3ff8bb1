s2sim_test(test_scoring
  SOURCES
    centerline_test.cpp
    collisions_test.cpp
    comfort_checks_test.cpp
    comfort_vectors_test.cpp
    map_objects_test.cpp
    metrics_test.cpp
    pdm_closed_test.cpp
    polygon_predicates_test.cpp
    reference_cache_test.cpp
    savitzky_golay_test.cpp
    scene_maps_test.cpp
    scene_preparation_test.cpp
    scene_scorer_test.cpp
    scoring_case_io_test.cpp
    scoring_case_layers_test.cpp
    lane_baseline_test.cpp
    pdm_corridor_test.cpp
    two_frame_comfort_test.cpp
  LIBS s2sim_scoring s2sim_maps s2sim_sim nlohmann_json::nlohmann_json)

s2sim_test(test_scoring_vectors
  SOURCES
    scoring_case_internals_test.cpp
    scoring_case_vectors_test.cpp
  LIBS s2sim_scoring)

# Real scenes mined from one SUMO log (libsumo in-process).
s2sim_test(test_scoring_scenes
  SOURCES
    ../scenarios/lsan_suppressions.cpp
    stored_scenes_test.cpp
  LIBS s2sim_scoring s2sim_scenarios)
