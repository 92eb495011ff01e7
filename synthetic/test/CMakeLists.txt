# Unit tests of tailsim_synthetic: the section data against the published features, and
# the check that the shipped data set is what the generator makes.
tailsim_add_test(NAME synthetic_test
  SOURCES section_data_test.cpp
  LIBS tailsim_synthetic tailsim_windtunnel_data tailsim_flight_data fmt::fmt)
target_compile_definitions(synthetic_test PRIVATE
  TAILSIM_GENERATOR_EXE="$<TARGET_FILE:tailsim_generate_section_data>")
add_dependencies(synthetic_test tailsim_generate_section_data)
