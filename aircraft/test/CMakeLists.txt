# The aircraft definition and its file (workflows/aircraft_file.h) against the built-in
# Twin Otter.
tailsim_add_test(NAME aircraft_test
  SOURCES loading_table_test.cpp
  LIBS tailsim_aircraft)
