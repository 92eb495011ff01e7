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
  table_slice.cpp
  hdf5_file.cpp
  table_hdf5.cpp
  atomic_file.cpp
  aero_database.cpp
  quoted_text.cpp
)
tailsim_module(tailsim_core core)
target_link_libraries(tailsim_core
  PUBLIC Eigen3::Eigen hdf5::hdf5)
