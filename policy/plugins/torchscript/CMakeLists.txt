# The TorchScript policy host: a plugin like any user's (it only needs plugin_abi.h from s2sim),
# linked against Debian's libtorch 1.13 (CPU). Torch headers stay inside torchscript_policy.cpp.
# Built when S2SIM_WITH_TORCH is ON (policy/CMakeLists.txt); README.md documents the module
# signature and the sidecar JSON.
find_package(Torch REQUIRED)
add_library(torchscript_policy MODULE torchscript_policy.cpp)
target_include_directories(torchscript_policy PRIVATE ${PROJECT_SOURCE_DIR}/policy/include)
# Torch's imported targets carry their include directories, which CMake treats as SYSTEM, so
# -Werror applies to this plugin's code only.
target_link_libraries(torchscript_policy PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json
  ${CMAKE_DL_LIBS})
s2sim_warnings(torchscript_policy)
# Never unloaded (RTLD_NODELETE): s2sim dlcloses a plugin with its last policy, and unloading
# libtorch under its live intra-op/OpenMP threads and static registries is not safe; loading the
# plugin again then reuses the same libtorch.
target_link_options(torchscript_policy PRIVATE LINKER:-z,nodelete)
set_target_properties(torchscript_policy PROPERTIES
  PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
