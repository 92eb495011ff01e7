tailsim_add_test(NAME flight_data_test
  SOURCES maneuver_test.cpp maneuver_metadata_test.cpp channel_vocabulary_test.cpp
          maneuver_checks_test.cpp csv_reader_test.cpp sidpac_mat_reader_test.cpp
          campaign_hdf5_test.cpp mat_v5_structure_test.cpp
  # matio writes the small .mat files the SIDPAC reader tests read; zlib compresses the
  # hand-made miCOMPRESSED elements of the structure tests.
  LIBS tailsim_flight_data PkgConfig::MATIO ZLIB::ZLIB)
tailsim_add_nasa_test(NAME flight_data_nasa_test
  SOURCES nasa_files_test.cpp nasa_mat_damage_test.cpp
  LIBS tailsim_flight_data)
