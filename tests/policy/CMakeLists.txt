# Test plugins, loaded by path like any user's plugin.
function(s2sim_test_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/policy/include)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  s2sim_warnings(${name})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden)
endfunction()
s2sim_test_plugin(missing_symbol SOURCES plugins/missing_symbol.c)
s2sim_test_plugin(bad_abi_version SOURCES plugins/bad_header.c DEFINES BAD_ABI_VERSION)
s2sim_test_plugin(bad_struct_size SOURCES plugins/bad_header.c)
s2sim_test_plugin(misbehaving SOURCES plugins/misbehaving.cpp)
s2sim_test_plugin(sensor_probe SOURCES plugins/sensor_probe.c)
# The example plugin built, unchanged, against the frozen ABI v1 header: v1 plugins keep working.
s2sim_test_plugin(example_constant_velocity_v1
  SOURCES ${PROJECT_SOURCE_DIR}/policy/plugins/example_constant_velocity/example_constant_velocity.c)
target_include_directories(example_constant_velocity_v1 BEFORE PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/plugins/abi_v1)
target_link_libraries(example_constant_velocity_v1 PRIVATE m)

s2sim_test(test_policy
  SOURCES
    builtin_policies_test.cpp
    guarded_policy_test.cpp
    guarded_policy_threads_test.cpp
    idm_lane_follow_test.cpp
    plugin_loading_test.cpp
    python_float_test.cpp
  LIBS s2sim_policy)
add_dependencies(test_policy example_constant_velocity missing_symbol bad_abi_version
  bad_struct_size misbehaving sensor_probe example_constant_velocity_v1)

# Sensors through ABI v2 (and v1 plugins unchanged) on scenes mined in-process with libsumo.
s2sim_test(test_policy_sensors
  SOURCES
    ../scenarios/lsan_suppressions.cpp
    sensor_delivery_test.cpp
  LIBS s2sim_policy s2sim_scenarios)
add_dependencies(test_policy_sensors example_constant_velocity sensor_probe
  example_constant_velocity_v1)

# The remote-policy protocol: messages and framing (no processes).
file(GLOB wire_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wire/*_test.cpp)
if(wire_tests)
  s2sim_test(test_policy_wire SOURCES ${wire_tests} LIBS s2sim_policy)
  target_include_directories(test_policy_wire SYSTEM PRIVATE ${MSGPACK_INCLUDE_DIR})
  target_compile_definitions(test_policy_wire PRIVATE MSGPACK_NO_BOOST)
endif()

# Remote policies end to end: servers started, killed and hung; isolation; the Python package.
file(GLOB remote_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/remote/*_test.cpp)
if(remote_tests)
  s2sim_test(test_policy_remote SOURCES ../scenarios/lsan_suppressions.cpp ${remote_tests}
    LIBS s2sim_policy s2sim_scenarios)
  target_include_directories(test_policy_remote SYSTEM PRIVATE ${MSGPACK_INCLUDE_DIR})
  target_compile_definitions(test_policy_remote PRIVATE MSGPACK_NO_BOOST)
  add_dependencies(test_policy_remote s2sim misbehaving example_constant_velocity)
endif()

if(S2SIM_WITH_TORCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/torchscript/CMakeLists.txt)
  add_subdirectory(torchscript)
endif()

# A plugin that crashes its process on one scene: what --isolate protects a run from.
s2sim_test_plugin(crashing_policy SOURCES remote/crashing_plugin.c)
if(TARGET test_policy_remote)
  add_dependencies(test_policy_remote crashing_policy)
endif()
