# tailsim_flight_data: maneuver records (CSV, SIDPAC .mat, tailsim HDF5), checked on read.
add_library(tailsim_flight_data STATIC
  maneuver.cpp
  maneuver_metadata.cpp
  channel_vocabulary.cpp
  maneuver_checks.cpp
  csv_reader.cpp
  sidpac_mat_reader.cpp
  mat_v5_structure.cpp
  campaign_hdf5.cpp
  read_maneuver.cpp
)
tailsim_module(tailsim_flight_data flight_data)
target_link_libraries(tailsim_flight_data
  PUBLIC tailsim_core
  PRIVATE PkgConfig::MATIO ZLIB::ZLIB)
