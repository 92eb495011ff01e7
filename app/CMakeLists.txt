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
  trim_command.cpp
  vn_command.cpp
  replay_json.cpp
  replay_command.cpp
  sim_command.cpp
  pushover_command.cpp
  tune_command.cpp
  pipeline_command.cpp
  accept_command.cpp
  lineage_show.cpp
)
tailsim_module(tailsim_cli app NO_INSTALL)
target_link_libraries(tailsim_cli
  PUBLIC tailsim_workflows CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tailsim_version)

add_executable(tailsim main.cpp)
target_link_libraries(tailsim PRIVATE tailsim_cli tailsim_options)
# build/<preset>/tailsim, the path the README and scripts use.
set_target_properties(tailsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS tailsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
