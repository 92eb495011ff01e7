# Unit tests of tailsim_synthetic: the section data (the Twin Otter's and the SYNTHETIC
# trainer's) against the published(-like) features, and the checks that the shipped data
# sets are what the generator makes.
tailsim_add_test(NAME synthetic_test
  SOURCES section_data_test.cpp trainer_section_data_test.cpp
  LIBS tailsim_synthetic tailsim_windtunnel_data tailsim_flight_data fmt::fmt)
target_compile_definitions(synthetic_test PRIVATE
  TAILSIM_GENERATOR_EXE="$<TARGET_FILE:tailsim_generate_section_data>")
add_dependencies(synthetic_test tailsim_generate_section_data)
