# The `tailsim` command-line program: one executable, one file per subcommand.
find_package(tomlplusplus REQUIRED)
add_library(tailsim_cli STATIC
  build_command.cpp
  campaign_estimation.cpp
  campaign_generator.cpp
  check_command.cpp
  cli_app.cpp
  data_commands.cpp
  database_source.cpp
  db_commands.cpp
  estimate_command.cpp
  linear_command.cpp
  trim_command.cpp
  vn_command.cpp
  maneuver_replay.cpp
  replay_start_window.cpp
  replay_json.cpp
  replay_command.cpp
  sim_case.cpp
  sim_command.cpp
  estimate_output_error.cpp
  pushover_command.cpp
  tuning_parameters.cpp
  tuning_model.cpp
  tune_command.cpp
  database_tuning.cpp
  toml_reader.cpp
  pipeline_campaign.cpp
  pipeline_run.cpp
  pipeline_report.cpp
  pipeline_command.cpp
)
target_include_directories(tailsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tailsim_cli
  PUBLIC tailsim_flight_data tailsim_estimation tailsim_database_builder tailsim_simulator tailsim_report
         tailsim_version CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tomlplusplus::tomlplusplus Ceres::ceres)

add_executable(tailsim main.cpp)
target_link_libraries(tailsim PRIVATE tailsim_cli)
# build/<preset>/tailsim, the path the README and scripts use.
set_target_properties(tailsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Regenerates the SYNTHETIC reference campaign data/campaign/ (docs/campaign.md).
add_executable(tailsim_generate_campaign tools/generate_campaign.cpp)
target_link_libraries(tailsim_generate_campaign PRIVATE tailsim_cli)
