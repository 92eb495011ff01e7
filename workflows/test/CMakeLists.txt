# Unit tests of tailsim_workflows' configuration readers (build and pipeline campaigns, sim
# cases, model files): the allowed range of every number, strict keys, the shipped files
# and the docs' examples still reading.
tailsim_add_test(NAME workflows_test
  SOURCES toml_reader_test.cpp build_campaign_test.cpp sim_case_test.cpp
          pipeline_campaign_test.cpp equation_error_model_test.cpp
          records_mass_properties_test.cpp aircraft_file_test.cpp
  LIBS tailsim_workflows)

# The Monte Carlo risk pieces (risk_analysis.h and what it uses).
tailsim_add_test(NAME risk_test
  SOURCES risk_test.cpp
  LIBS tailsim_workflows)
