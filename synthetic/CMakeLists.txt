# tailsim_synthetic: the SYNTHETIC data tailsim makes for itself, kept apart from the
# modules that judge data: OSU-like tailplane section data (section_data.h), the reference
# Twin Otter model built from them (reference_twin_otter.h), the SYNTHETIC trainer
# (reference_trainer.h), both by name (builtin_reference.h), and the flight-test campaigns
# flown on them (campaign_generator.h). Uses every domain module; only workflows, the
# command line, tests and benchmarks use it.
add_library(tailsim_synthetic STATIC
  section_data.cpp
  reference_twin_otter.cpp
  reference_trainer.cpp
  linear_reference_totals.cpp
  builtin_reference.cpp
  campaign_generator.cpp
)
tailsim_module(tailsim_synthetic synthetic)
target_link_libraries(tailsim_synthetic
  PUBLIC tailsim_core tailsim_flight_data tailsim_windtunnel_data tailsim_database_builder
         tailsim_simulator tailsim_aircraft
  PRIVATE tailsim_estimation fmt::fmt)

# Regenerates data/windtunnel/osu_twin_otter_synthetic.csv (see data/windtunnel/README.md).
add_executable(tailsim_generate_section_data tools/generate_section_data.cpp)
target_link_libraries(tailsim_generate_section_data PRIVATE tailsim_synthetic tailsim_options CLI11::CLI11)

# Regenerates data/campaigns/reference_totals.csv (docs/database-build.md).
add_executable(tailsim_write_reference_totals tools/write_reference_totals.cpp)
target_link_libraries(tailsim_write_reference_totals PRIVATE tailsim_synthetic tailsim_options CLI11::CLI11)

# Regenerates the SYNTHETIC reference campaign data/campaign/ (docs/campaign.md).
add_executable(tailsim_generate_campaign tools/generate_campaign.cpp)
target_link_libraries(tailsim_generate_campaign PRIVATE tailsim_synthetic tailsim_options CLI11::CLI11)
# build/<preset>/<tool>, beside the tailsim program.
set_target_properties(tailsim_generate_section_data tailsim_write_reference_totals
                      tailsim_generate_campaign PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
