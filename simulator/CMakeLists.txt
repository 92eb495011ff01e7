# tailsim_simulator: the embedded 6-DOF nonlinear simulator. Uses core only.
# The dynamics core (rigid body, RK4, composite state, elevator circuit, pilot model) is
# header-only templates on the scalar type; the .cpp files hold the non-template parts and
# the explicit instances of the heavy templates for the scalars the library uses (double and
# its Jets: aero_buildup.cpp, aircraft_model.cpp, aircraft_model_jets.cpp, simulation.cpp),
# compiled once rather than in every file that uses them (extern templates in the headers).
add_library(tailsim_simulator STATIC
  elevator_circuit.cpp
  pilot_model.cpp
  linear_database.cpp
  configured_database.cpp
  aero_buildup.cpp
  aircraft_model.cpp
  aircraft_model_jets.cpp
  trim.cpp
  loading_table.cpp
  linearization.cpp
  flight_modes.cpp
  simulation.cpp
  fit_metrics.cpp
  replay.cpp
  batch.cpp
  aero_adjustments.cpp
  pilot_gain.cpp
  tail_limits.cpp
  pushover_profile.cpp
  pushover_run.cpp
  pushover_assessment.cpp
  pushover_battery.cpp
  vn_diagram.cpp
  step_response.cpp
)
tailsim_module(tailsim_simulator simulator)
find_package(Threads REQUIRED)  # batch.h runs on std::thread
target_link_libraries(tailsim_simulator PUBLIC tailsim_core Eigen3::Eigen Threads::Threads
  PRIVATE fmt::fmt Ceres::ceres)  # Ceres for ceres::Jet only (trim, linearization, pilot gain,
                                 # the Jet instances)
