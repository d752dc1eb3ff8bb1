configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/s2sim/sim/version.h @ONLY)

s2sim_library(sim
  SOURCES
    src/atomic_file.cpp
    src/content_hash.cpp
    src/json_input.cpp
    src/kinematic_bicycle.cpp
    src/lqr_tracker.cpp
    src/oriented_box.cpp
    src/rollout.cpp
    src/sealed_payload.cpp
    src/trajectory_interpolation.cpp
    src/worker_pool.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json
  PRIVATE_DEPS Eigen3::Eigen OpenSSL::Crypto)
target_include_directories(s2sim_sim PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

# What the reference caches are keyed by instead of the git revision (cmake/source_digest.cmake).
set(S2SIM_SOURCE_DIGEST_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/s2sim/sim/source_digest.h)
add_custom_target(s2sim_source_digest
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${S2SIM_SOURCE_DIGEST_HEADER}
          "-DTOOLCHAIN=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${CMAKE_SOURCE_DIR}/cmake/source_digest.cmake
  BYPRODUCTS ${S2SIM_SOURCE_DIGEST_HEADER}
  COMMENT "Digesting the sources the reference caches depend on")
add_dependencies(s2sim_sim s2sim_source_digest)
