# The `tailsim` command-line program: one file per subcommand, each parsing its options,
# calling workflows/ (or a domain module) and writing the terminal and JSON output.
add_library(tailsim_cli STATIC
  cli_app.cpp
  error_report.cpp
  usage_hint.cpp
  build_command.cpp
  check_command.cpp
  data_commands.cpp
  db_commands.cpp
  envelope_json.cpp
  envelope_warnings.cpp
  db_export_command.cpp
  mass_properties_json.cpp
  estimate_command.cpp
  estimate_output_error.cpp
  estimate_frequency_domain.cpp
  linear_command.cpp
  aircraft_option.cpp
  trim_command.cpp
  vn_command.cpp
  replay_json.cpp
  replay_command.cpp
  sim_command.cpp
  pushover_command.cpp
  risk_command.cpp
  db_uncertainty_command.cpp
  tune_command.cpp
  pipeline_command.cpp
  accept_command.cpp
  lineage_show.cpp
)
tailsim_module(tailsim_cli app NO_INSTALL)
target_link_libraries(tailsim_cli
  PUBLIC tailsim_workflows CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tailsim_version)
# MPI (optional): with it, `mpirun -n K tailsim risk ...` splits the samples over the ranks
# (process_group.h); without it tailsim risk runs on threads and refuses a multi-rank job.
option(TAILSIM_WITH_MPI "Build tailsim risk's MPI mode when MPI is found" ON)
if(TAILSIM_WITH_MPI)
  find_package(MPI COMPONENTS C QUIET)
endif()
# Its own library, so that only process_group.cpp sees MPI's headers and flags.
add_library(tailsim_process_group STATIC process_group.cpp)
target_link_libraries(tailsim_process_group PRIVATE tailsim_core tailsim_options tailsim_cli)
target_link_libraries(tailsim_cli PRIVATE tailsim_process_group)
if(MPI_C_FOUND)
  target_link_libraries(tailsim_process_group PRIVATE MPI::MPI_C)
  # The C API only: no OpenMPI/MPICH C++ bindings (they need libmpi_cxx).
  target_compile_definitions(tailsim_process_group
    PRIVATE TAILSIM_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  message(STATUS "tailsim risk: MPI mode on (${MPI_C_LIBRARIES})")
else()
  message(STATUS "tailsim risk: MPI not found, threads only")
endif()

add_executable(tailsim main.cpp)
target_link_libraries(tailsim PRIVATE tailsim_cli tailsim_options)
# build/<preset>/tailsim, the path the README and scripts use.
set_target_properties(tailsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS tailsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
