# Google Benchmark programs; built with the rest, run explicitly (never by ctest), e.g.
#   build/tests/bench/bench_rollout --benchmark_min_time=2
#   build/tests/bench/bench_scoring
add_executable(bench_rollout bench_rollout.cpp)
target_link_libraries(bench_rollout PRIVATE s2sim_sim s2sim_scoring benchmark::benchmark)
s2sim_warnings(bench_rollout)

add_executable(bench_maps bench_maps.cpp)
target_link_libraries(bench_maps PRIVATE s2sim_sensors s2sim_maps s2sim_sim benchmark::benchmark)
target_compile_definitions(bench_maps PRIVATE
  S2SIM_SHARED_DIR="${S2SIM_SHARED_DIR}" S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
s2sim_warnings(bench_maps)

#   build/tests/bench/bench_scenes
add_executable(bench_scenes bench_scenes.cpp)
target_link_libraries(bench_scenes PRIVATE s2sim_scenarios benchmark::benchmark)
target_compile_definitions(bench_scenes PRIVATE S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
s2sim_warnings(bench_scenes)

add_executable(bench_scoring scoring_bench.cpp)
target_link_libraries(bench_scoring PRIVATE s2sim_scoring TBB::tbb benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench_scoring PRIVATE S2SIM_SHARED_DIR="${S2SIM_SHARED_DIR}")
s2sim_warnings(bench_scoring)

#   build/tests/bench/bench_centerline (Centerline::project: nearest chunk first vs in order)
add_executable(bench_centerline bench_centerline.cpp)
target_link_libraries(bench_centerline PRIVATE s2sim_scoring benchmark::benchmark)
s2sim_warnings(bench_centerline)

#   build/tests/bench/bench_scene_preparation
add_executable(bench_scene_preparation bench_scene_preparation.cpp ../scenarios/lsan_suppressions.cpp)
target_link_libraries(bench_scene_preparation PRIVATE s2sim_scoring s2sim_scenarios benchmark::benchmark)
s2sim_warnings(bench_scene_preparation)


#   build/tests/bench/bench_sensors (cameras, LiDAR, BEV targets on mined navmini scenes)
file(GLOB sensor_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_sensors*.cpp)
if(sensor_bench_sources)
  add_executable(bench_sensors ${sensor_bench_sources})
  target_link_libraries(bench_sensors PRIVATE s2sim_sensors s2sim_scenarios s2sim_maps
                        benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(bench_sensors PRIVATE
    S2SIM_SHARED_DIR="${S2SIM_SHARED_DIR}" S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  s2sim_warnings(bench_sensors)
endif()

# s2sim compare on two navtest-sized runs (12,146 scenes; target <= 2 s):
#   build/tests/bench/bench_compare
add_executable(bench_compare bench_compare.cpp)
target_link_libraries(bench_compare PRIVATE s2sim_replay s2sim_eval benchmark::benchmark)
s2sim_warnings(bench_compare)

# The remote-policy protocol on loopback: per-observation overhead with a 1920x1080 camera, and
# observations/s with batches of 1, 8 and 32 (build/tests/bench/bench_remote).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_remote.cpp)
  add_executable(bench_remote bench_remote.cpp)
  target_link_libraries(bench_remote PRIVATE s2sim_policy benchmark::benchmark)
  target_compile_definitions(bench_remote PRIVATE S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    S2SIM_PYTHON="${S2SIM_PYTHON}")
  s2sim_warnings(bench_remote)
endif()

#   OPENBLAS_NUM_THREADS=1 build/tests/bench/bench_torchscript (the TorchScript Ego-Status MLP
#   plugin, ms per plan)
if(S2SIM_WITH_TORCH)
  add_executable(bench_torchscript bench_torchscript.cpp)
  target_link_libraries(bench_torchscript PRIVATE s2sim_policy benchmark::benchmark)
  target_compile_definitions(bench_torchscript PRIVATE S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    S2SIM_BINARY_DIR="${CMAKE_BINARY_DIR}" S2SIM_PYTHON="${S2SIM_PYTHON}")
  s2sim_warnings(bench_torchscript)
  add_dependencies(bench_torchscript torchscript_policy)
endif()

#   build/tests/bench/bench_closed_loop (closed-loop steps per second, log, idm and sumo agents)
add_executable(bench_closed_loop bench_closed_loop.cpp ../scenarios/lsan_suppressions.cpp)
target_link_libraries(bench_closed_loop PRIVATE s2sim_closed_loop benchmark::benchmark)
s2sim_warnings(bench_closed_loop)
