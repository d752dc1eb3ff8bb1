include(GoogleTest)
set(S2SIM_TEST_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Where the project's shared reference material lives (NAVSIM vectors, real-world maps).
set(S2SIM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the repo")
get_filename_component(S2SIM_SHARED_DIR "${S2SIM_SHARED_DIR}" ABSOLUTE)

# GoogleTest and nlohmann/json cost about 2 and 3 s of compiler time per test file, more than
# most tests' own code: they are precompiled once, in an executable target with the test
# executables' flags, and reused by every test executable.
set(S2SIM_TEST_DEFINITIONS
  S2SIM_SHARED_DIR="${S2SIM_SHARED_DIR}"
  S2SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  S2SIM_BINARY_DIR="${CMAKE_BINARY_DIR}"
  S2SIM_PYTHON="${S2SIM_PYTHON}")
add_executable(s2sim_test_pch cmake/test_pch.cpp)
target_link_libraries(s2sim_test_pch PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(s2sim_test_pch PRIVATE ${S2SIM_TEST_DEFINITIONS})
function(s2sim_test_warnings target)
  s2sim_without_gcc12_string_warnings(${target})
endfunction()
s2sim_warnings(s2sim_test_pch)
s2sim_test_warnings(s2sim_test_pch)
s2sim_precompiled_headers(s2sim_test_pch PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)

# s2sim_test(<name> SOURCES ... LIBS ... [LABELS ...])
# Labels: "slow" marks end-to-end tests that CI runs only in the Release pass.
function(s2sim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # The sanitizer pass leaves slow tests out (scripts/test.sh), so its tree does not build them
  # (`cmake --build build-sanitize --target NAME` still can) and ctest skips them unbuilt.
  set(optional 0)
  if(S2SIM_SANITIZE AND "slow" IN_LIST ARG_LABELS)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    set(optional 1)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE ${S2SIM_TEST_DEFINITIONS})
  s2sim_warnings(${name})
  s2sim_test_warnings(${name})
  s2sim_precompiled_headers(${name} REUSE_FROM s2sim_test_pch)
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  # One ctest test per GoogleTest suite (tests/cmake/add_gtest_suites.cmake says why).
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_suites_include.cmake")
  file(GENERATE OUTPUT "${include_file}" CONTENT
"set(S2SIM_SUITES_EXE [==[$<TARGET_FILE:${name}>]==])
set(S2SIM_SUITES_TARGET [==[${name}]==])
set(S2SIM_SUITES_OPTIONAL ${optional})
set(S2SIM_SUITES_LABELS [==[${labels}]==])
set(S2SIM_SUITES_TIMEOUT 900)
set(S2SIM_SUITES_WORKDIR [==[${CMAKE_CURRENT_BINARY_DIR}]==])
set(S2SIM_SUITES_CACHE [==[${CMAKE_CURRENT_BINARY_DIR}/${name}_suites.cmake]==])
include([==[${S2SIM_TEST_SOURCE_DIR}/cmake/add_gtest_suites.cmake]==])
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()

foreach(folder sim maps scenarios scoring sensors policy closed_loop eval replay app python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# The sanitizer tree runs the fuzz harnesses on their corpora and mutants of them (tests/fuzz);
# a clang S2SIM_FUZZ tree adds that folder itself, as libFuzzer harnesses.
if(S2SIM_SANITIZE AND NOT S2SIM_FUZZ)
  add_subdirectory(fuzz)
endif()

if(S2SIM_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The reference caches' source digest (cmake/source_digest.cmake).
add_test(NAME SourceDigest
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_SOURCE_DIR}/cmake/source_digest.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/source_digest_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_digest_test.cmake)
set_tests_properties(SourceDigest PROPERTIES LABELS unit)
