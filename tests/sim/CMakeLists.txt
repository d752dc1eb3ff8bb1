s2sim_test(test_sim
  SOURCES
    content_hash_test.cpp
    sealed_payload_test.cpp
    rollout_vectors_test.cpp
    rollout_properties_test.cpp
    trajectory_interpolation_test.cpp
  LIBS s2sim_sim nlohmann_json::nlohmann_json)

# write_file_atomically on devices, links, FIFOs, sockets; an output that is an input.
s2sim_test(test_sim_atomic_file
  SOURCES
    atomic_file_test.cpp
  LIBS s2sim_sim)

s2sim_test(test_sim_worker_pool
  SOURCES
    worker_pool_test.cpp
  LIBS s2sim_sim)
