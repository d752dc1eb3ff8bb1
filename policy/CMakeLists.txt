s2sim_library(policy
  SOURCES
    src/builtin_constant_velocity.cpp
    src/builtin_human.cpp
    src/builtin_idm_lane_follow.cpp
    src/builtin_pdm_closed.cpp
    src/builtin_policies.cpp
    src/guarded_policy.cpp
    src/observation_builder.cpp
    src/plan_validation.cpp
    src/trajectory_sampling_option.cpp
    src/python_float.cpp
    src/policy_config.cpp
    src/plugin_policy.cpp
    src/remote_protocol.cpp
    src/frame_socket.cpp
    src/remote_policy.cpp
    src/policy_host.cpp
  PUBLIC_DEPS s2sim_scoring s2sim_sensors s2sim_scenarios s2sim_maps
  PRIVATE_DEPS ${CMAKE_DL_LIBS} Threads::Threads TBB::tbb spdlog::spdlog)

add_subdirectory(plugins/example_constant_velocity)
add_subdirectory(plugins/example_front_camera)
if(S2SIM_WITH_TORCH)
  add_subdirectory(plugins/torchscript)
endif()
target_include_directories(s2sim_policy SYSTEM PRIVATE ${MSGPACK_INCLUDE_DIR})
target_compile_definitions(s2sim_policy PRIVATE MSGPACK_NO_BOOST)
