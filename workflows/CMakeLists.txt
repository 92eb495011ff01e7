# tailsim_workflows: what combines the domain modules into a user's jobs: the pipeline
# (pipeline_run.h), campaign estimation per configuration and alpha bin, the build
# campaign and sim case files, equation-error and output-error model presets, replay of
# flight records through the simulator, and tuning a database against them. May use every
# module below; nothing below may include it (tests/check_module_dependencies.cmake). The
# command line (app/) adds argument parsing and terminal and JSON output only.
find_package(tomlplusplus REQUIRED)
add_library(tailsim_workflows STATIC
  range.cpp
  toml_reader.cpp
  aircraft_file.cpp
  build_campaign.cpp
  campaign_estimation.cpp
  flight_coverage.cpp
  envelope_check.cpp
  database_source.cpp
  equation_error_model.cpp
  output_error_fit.cpp
  sim_case.cpp
  maneuver_replay.cpp
  replay_start_window.cpp
  tuning_parameters.cpp
  tuning_model.cpp
  database_tuning.cpp
  fit_change.cpp
  channel_display.cpp
  pipeline_campaign.cpp
  validation_replay.cpp
  derived_database.cpp
  candidate_acceptance.cpp
  records_mass_properties.cpp
  pipeline_run.cpp
  pipeline_report.cpp
  uncertainty_model.cpp
  database_realisation.cpp
  binomial_interval.cpp
  rank_correlation.cpp
  risk_analysis.cpp
  uncertainty_model_file.cpp
)
tailsim_module(tailsim_workflows workflows)
target_link_libraries(tailsim_workflows
  PUBLIC tailsim_core tailsim_flight_data tailsim_estimation tailsim_windtunnel_data
         tailsim_database_builder tailsim_simulator tailsim_aircraft tailsim_report tailsim_synthetic
  PRIVATE $<BUILD_INTERFACE:tailsim_version> tomlplusplus::tomlplusplus fmt::fmt Ceres::ceres)
