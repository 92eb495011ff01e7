# tailsim_windtunnel_data: 2-D tailplane section runs (Cl, Cd, Cm, Ch vs alpha, elevator),
# their CSV and HDF5 formats, checks on read, features.
# Uses core only.
add_library(tailsim_windtunnel_data STATIC
  section_checks.cpp
  section_csv.cpp
  section_hdf5.cpp
  section_features.cpp
)
tailsim_module(tailsim_windtunnel_data windtunnel_data)
target_link_libraries(tailsim_windtunnel_data PUBLIC tailsim_core PRIVATE fmt::fmt)

