# tailsim_aircraft: one aircraft's definition (geometry, tail constants, downwash and
# propellers, loadings, elevator circuit, pilot) and the built-in Twin Otter. Uses core,
# database_builder and simulator; read from a TOML file by workflows/aircraft_file.h.
add_library(tailsim_aircraft STATIC
  aircraft_definition.cpp
  twin_otter.cpp
)
tailsim_module(tailsim_aircraft aircraft)
target_link_libraries(tailsim_aircraft
  PUBLIC tailsim_core tailsim_database_builder tailsim_simulator)
