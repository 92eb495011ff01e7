# Unit tests of tailsim_simulator (tailsim_add_test). Ceres is used only for ceres::Jet.
tailsim_add_test(NAME simulator_test
  SOURCES rigid_body_test.cpp rk4_test.cpp state_vector_test.cpp
          elevator_circuit_test.cpp pilot_model_test.cpp
          aero_buildup_test.cpp downwash_lag_test.cpp aircraft_model_test.cpp
          trim_test.cpp linearization_test.cpp flight_modes_test.cpp shared_grid_buildup_test.cpp
  LIBS tailsim_simulator tailsim_aircraft Ceres::ceres)

# Runs, replay and batch (simulation.h, replay.h, batch.h).
tailsim_add_test(NAME simulation_test
  SOURCES simulation_test.cpp fit_metrics_test.cpp replay_test.cpp batch_test.cpp
          pilot_gain_test.cpp
  LIBS tailsim_simulator tailsim_aircraft Ceres::ceres)

# Pushovers on the reference database (tests may link the synthetic module).
tailsim_add_test(NAME pushover_test
  SOURCES pushover_test.cpp pushover_assessment_test.cpp
  LIBS tailsim_simulator tailsim_aircraft tailsim_synthetic)

# Tail limits and the tail-stall-limited V-n diagram (tail_limits.h, vn_diagram.h).
tailsim_add_test(NAME vn_diagram_test
  SOURCES tail_limits_test.cpp vn_diagram_test.cpp
  LIBS tailsim_simulator tailsim_aircraft tailsim_synthetic)

# The database held at a run's flap and CT against the whole reference database.
tailsim_add_test(NAME configured_database_test
  SOURCES configured_database_test.cpp
  LIBS tailsim_simulator tailsim_aircraft tailsim_synthetic Ceres::ceres)
