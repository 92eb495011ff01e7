# tailsim_core: units, atmosphere, gridded tables and their HDF5 I/O, and what every reader
# shares for text (file content quoted in messages, byte-order marks). Uses no other module.
add_library(tailsim_core STATIC
  input_error.cpp
  numerical_error.cpp
  ice_state.cpp
  units.cpp
  atmosphere.cpp
  airspeed.cpp
  gridded_table.cpp
  elevator_increment.cpp
  table_slice.cpp
  hdf5_file.cpp
  table_hdf5.cpp
  atomic_file.cpp
  atomic_directory.cpp
  regular_file.cpp
  sha256.cpp
  hdf5_seal.cpp
  hdf5_probe.cpp
  mass_properties.cpp
  mass_properties_hdf5.cpp
  aero_database.cpp
  table_envelope.cpp
  nearest_name.cpp
  quoted_text.cpp
)
tailsim_module(tailsim_core core)
find_package(OpenSSL REQUIRED)
target_link_libraries(tailsim_core
  PUBLIC Eigen3::Eigen hdf5::hdf5
  PRIVATE OpenSSL::Crypto)
