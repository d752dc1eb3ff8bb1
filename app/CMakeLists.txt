# The s2sim command-line tool: one file per subcommand, registered in main.cpp.
add_executable(s2sim
  main.cpp
  compare_command.cpp
  merge_command.cpp
  dataset_command.cpp
  replay_command.cpp
  report_command.cpp
  eval_command.cpp
  policy_host_command.cpp
  export_case_command.cpp
  score_command.cpp
  map_command.cpp
  render_command.cpp
  scenes_command.cpp
  simulate_command.cpp
  option_checks.cpp
  standard_output.cpp)
target_link_libraries(s2sim PRIVATE s2sim_sim s2sim_maps s2sim_scenarios s2sim_scoring s2sim_sensors s2sim_policy s2sim_eval s2sim_replay CLI11::CLI11 nlohmann_json::nlohmann_json)
s2sim_warnings(s2sim)
# CLI11 alone costs about 9 s of compiler time per file; every subcommand file includes it.
s2sim_precompiled_headers(s2sim PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
set_target_properties(s2sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
s2sim_unity_build(s2sim)

# `eval --mpi` with Debian's OpenMPI (optional): MPI is seen by mpi_eval.cpp only.
find_package(MPI COMPONENTS C QUIET)
option(S2SIM_WITH_MPI "s2sim eval --mpi (needs libopenmpi-dev)" ${MPI_C_FOUND})
if(S2SIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_sources(s2sim PRIVATE mpi_eval.cpp)
  target_link_libraries(s2sim PRIVATE MPI::MPI_C)
else()
  target_sources(s2sim PRIVATE mpi_eval_disabled.cpp)
endif()
