# Unit tests of tailsim_windtunnel_data (tailsim_add_test).
tailsim_add_test(NAME windtunnel_data_test
  SOURCES section_checks_test.cpp section_csv_test.cpp section_hdf5_test.cpp
          section_features_test.cpp
  LIBS tailsim_windtunnel_data tailsim_flight_data fmt::fmt)  # flight_data: its test support
