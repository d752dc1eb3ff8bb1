cmake_minimum_required(VERSION 3.22)
project(s2sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(S2SIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(S2SIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(S2SIM_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
option(S2SIM_WITH_TORCH "Build the TorchScript policy plugin (needs libtorch-dev)" ON)
# libFuzzer harnesses (tests/fuzz, docs/fuzzing.md): needs clang; implies S2SIM_SANITIZE and
# instruments every library for coverage.
# Unity builds of the JSON- and CLI11-heavy targets (app, eval, replay): each of their files
# instantiates the same nlohmann::json and CLI11 templates, so batching them halves those
# targets' compile time (about a third of a cold sanitizer build). Off for quicker rebuilds of
# one file while editing.
option(S2SIM_UNITY_BUILD "Unity builds of the s2sim, s2sim_eval and s2sim_replay targets" ON)
option(S2SIM_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang only)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The precompiled headers (app/, tests/) are cacheable only with these sloppiness settings
  # and GCC's -fpch-preprocess (s2sim_precompiled_headers).
  set(ccache_launcher ${CMAKE_COMMAND} -E env
    CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
    ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${ccache_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ccache_launcher})
endif()

# Precompiled headers for a target (`target_precompile_headers` arguments after the target),
# with the flag ccache needs to cache what uses them.
function(s2sim_precompiled_headers target)
  target_precompile_headers(${target} ${ARGN})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fpch-preprocess)
  endif()
endfunction()

# GCC 12 at -O3 reports false positives inside std::string concatenation ("p" + to_string(i))
# once much JSON code is inlined into one translation unit (GCC bugs 105651, 106199): in the test
# files (GoogleTest and json precompiled) and in unity batches.
function(s2sim_without_gcc12_string_warnings target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-stringop-overread
      -Wno-array-bounds)
  endif()
endfunction()

# A target compiled in batches of 8 files when S2SIM_UNITY_BUILD is on. Helpers in anonymous
# namespaces must then have names unique within the target (the compiler reports clashes).
function(s2sim_unity_build target)
  if(S2SIM_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    s2sim_without_gcc12_string_warnings(${target})
  endif()
endfunction()

if(S2SIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "S2SIM_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(S2SIM_SANITIZE ON)
  # Coverage for libFuzzer in every library; the harnesses add -fsanitize=fuzzer (main) at link.
  # GCC-only warning names (-Wno-restrict, ...) are not errors for clang.
  add_compile_options(-fsanitize=fuzzer-no-link -Wno-unknown-warning-option)
endif()
if(S2SIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every third-party package the project uses is found here, once, so a missing package fails at
# configure time with CMake's own message instead of deep inside some target.
# CGAL's module path ships an old FindEigen3: Eigen must be found in config mode.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(SUMO REQUIRED CONFIG PATHS /usr/share/sumo/cmake)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
# libcrypto: SHA-256 of content hashes (sim/src/content_hash.cpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)
# msgpack-cxx is used header-only (MSGPACK_NO_BOOST); its CMake config would pull in Boost.
find_path(MSGPACK_INCLUDE_DIR msgpack.hpp REQUIRED)
# Debian's interpreter, which has python3-numpy/-msgpack/-torch (a user's PATH may hold another).
find_program(S2SIM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
if(S2SIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(S2SIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Warnings are errors on project code only; third-party headers are included as SYSTEM by their
# imported targets.
# -Wno-restrict: GCC 12 at -O3 reports false positives inside std::string concatenation
# (GCC bug 105329).
function(s2sim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-restrict)
endfunction()

# One library per top-level folder: s2sim_<folder>, public headers under <folder>/include.
function(s2sim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(s2sim_${name} ${ARG_SOURCES})
  target_include_directories(s2sim_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(s2sim_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  s2sim_warnings(s2sim_${name})
endfunction()

execute_process(
  COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE S2SIM_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT S2SIM_GIT_REVISION)
  set(S2SIM_GIT_REVISION "unknown")
endif()

# Dependency direction: sim core <- maps <- scenarios <- {scoring, sensors} <- policy <- closed_loop <- eval <-
# replay <- app (the CLI).
# A folder joins the build as soon as it has a CMakeLists.txt.
foreach(folder sim maps scenarios scoring sensors policy closed_loop eval replay app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

if(S2SIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(S2SIM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
