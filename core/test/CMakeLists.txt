tailsim_add_test(NAME core_test
  SOURCES units_test.cpp atmosphere_test.cpp airspeed_test.cpp
          gridded_table_test.cpp table_hdf5_test.cpp atomic_file_test.cpp hdf5_file_test.cpp
          aero_database_test.cpp grid_point_test.cpp table_slice_test.cpp sha256_test.cpp
          quoted_text_test.cpp nearest_name_test.cpp byte_order_mark_test.cpp table_envelope_test.cpp
  LIBS tailsim_core Ceres::ceres)
