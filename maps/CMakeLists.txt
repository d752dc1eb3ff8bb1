s2sim_library(maps
  SOURCES
    src/area_union.cpp
    src/centreline.cpp
    src/content_hash.cpp
    src/coverage.cpp
    src/lane_area.cpp
    src/lane_smoothing.cpp
    src/lane_graph.cpp
    src/map.cpp
    src/map_builder.cpp
    src/map_polygon.cpp
    src/map_render.cpp
    src/map_name.cpp
    src/map_store.cpp
    src/polygon_index.cpp
    src/sumo_import.cpp
    src/sumo_net_reader.cpp
  PUBLIC_DEPS s2sim_sim
  PRIVATE_DEPS CGAL::CGAL pugixml::pugixml ZLIB::ZLIB ${OpenCV_LIBS})
target_compile_definitions(s2sim_maps PRIVATE S2SIM_MAPS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# GCC 12 with sanitizers reports a false -Wmaybe-uninitialized inside CGAL's Epic_converter
# (a default-constructed Line_2 returned by value), inlined into this file. CGAL's arrangement
# iterators downcast face handles in a way UBSan's vptr check rejects; the rest of UBSan stays on.
set(area_union_options -Wno-maybe-uninitialized)
if(S2SIM_SANITIZE)
  list(APPEND area_union_options -fno-sanitize=vptr)
endif()
set_source_files_properties(src/area_union.cpp PROPERTIES COMPILE_OPTIONS "${area_union_options}")
