# The TorchScript policy plugin (policy/plugins/torchscript) against the Python agent it exports.
# The test runs Debian's Python (S2SIM_PYTHON, with python3-torch 1.13 like libtorch-dev) to write
# a random-init, untrained Ego-Status MLP checkpoint and export it; it never trains anything.
s2sim_test(test_policy_torchscript
  SOURCES torchscript_policy_test.cpp
  LIBS s2sim_policy nlohmann_json::nlohmann_json)
add_dependencies(test_policy_torchscript torchscript_policy)
