# Fuzz harnesses (docs/fuzzing.md), built two ways:
# - S2SIM_FUZZ=ON (clang, scripts/fuzz.sh): libFuzzer harnesses with coverage, and a ctest smoke
#   run each, label "fuzz": a fixed number of executions from the seed corpus
#   (tests/fuzz/<target>/), new inputs going to a scratch folder in the build tree so the source
#   corpus stays as committed. RUNS keeps each smoke run near 10 s on a loaded 2-core machine.
# - otherwise, in the sanitizer tree (S2SIM_SANITIZE, GCC): the same harness sources with
#   replay_main.cpp as main, a ctest run each, label "fuzz": the seed corpus and RUNS blind,
#   deterministic mutants of it under ASan and UBSan. This is what CI runs: it reuses the
#   sanitizer tree's libraries instead of building every library a second time with clang.

add_custom_target(s2sim_fuzzers)

# s2sim_fuzzer(<target> RUNS <n> LIBS ... [SOURCES ...])
function(s2sim_fuzzer target)
  cmake_parse_arguments(ARG "" "RUNS" "LIBS;SOURCES" ${ARGN})
  set(name fuzz_${target})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/${target})
  if(S2SIM_FUZZ)
    add_executable(${name} ${name}.cpp ${ARG_SOURCES})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${name}.cpp replay_main.cpp ${ARG_SOURCES})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  s2sim_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(s2sim_fuzzers ${name})
  if(S2SIM_FUZZ)
    set(test_name ${name}_smoke)
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/smoke/${target})
    # -seed: the same mutations on every run; -timeout: one input taking longer is a finding.
    add_test(NAME ${name}_smoke
      COMMAND sh -c "rm -rf '${scratch}' && mkdir -p '${scratch}' && exec \"$0\" \"$@\""
        $<TARGET_FILE:${name}> -runs=${ARG_RUNS} -seed=1 -timeout=30 -rss_limit_mb=2048
        -print_final_stats=1 ${scratch} ${corpus})
  else()
    set(test_name ${name}_replay)
    add_test(NAME ${name}_replay COMMAND ${name} --runs ${ARG_RUNS} --seed 1 ${corpus})
  endif()
  set_tests_properties(${test_name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

s2sim_fuzzer(sumo_net RUNS 1000 LIBS s2sim_maps)
s2sim_fuzzer(scene_json RUNS 5000 LIBS s2sim_scenarios)
s2sim_fuzzer(scene_codec RUNS 1000 LIBS s2sim_scenarios)
s2sim_fuzzer(scoring_case RUNS 1000 LIBS s2sim_scoring)
s2sim_fuzzer(trajectory_file RUNS 2000 LIBS s2sim_scoring nlohmann_json::nlohmann_json)
s2sim_fuzzer(simulate RUNS 2000
  SOURCES ${CMAKE_SOURCE_DIR}/app/simulate_command.cpp ${CMAKE_SOURCE_DIR}/app/standard_output.cpp
  LIBS s2sim_scoring s2sim_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(fuzz_simulate PRIVATE ${CMAKE_SOURCE_DIR}/app)
s2sim_fuzzer(split_yaml RUNS 2000 LIBS s2sim_scenarios)
s2sim_fuzzer(camera_rig RUNS 2000 LIBS s2sim_sensors)
s2sim_fuzzer(plugin_reply RUNS 2000 LIBS s2sim_policy s2sim_scoring)
s2sim_fuzzer(remote_reply RUNS 20000 LIBS s2sim_policy)
