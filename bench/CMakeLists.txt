# tailsim_bench: lookup throughput of the gridded tables (build Release for figures).
add_executable(tailsim_bench table_lookup_bench.cpp)
target_link_libraries(tailsim_bench PRIVATE tailsim_core Ceres::ceres benchmark::benchmark
                                            tailsim_options)

# tailsim_estimation_bench: stepwise regression, 1,000 samples × 20 candidates.
add_executable(tailsim_estimation_bench estimation_bench.cpp)
target_link_libraries(tailsim_estimation_bench PRIVATE tailsim_estimation benchmark::benchmark
                                                       tailsim_options)

# tailsim_database_build_bench: full build of the Twin Otter database (goal < 5 s).
add_executable(tailsim_database_build_bench database_build_bench.cpp)
target_link_libraries(tailsim_database_build_bench PRIVATE tailsim_workflows benchmark::benchmark
                                                          tailsim_options)
# tailsim_simulator_bench: RK4 steps/s of the full build-up, a 20-s replay, a 1,000-run batch.
add_executable(tailsim_simulator_bench simulator_bench.cpp)
target_link_libraries(tailsim_simulator_bench PRIVATE tailsim_simulator tailsim_synthetic tailsim_aircraft
                                                      benchmark::benchmark
                                                      tailsim_options)
# tailsim_output_error_bench: output error, 1 .. 100 maneuvers × 20 s at 50 Hz.
add_executable(tailsim_output_error_bench output_error_bench.cpp)
target_link_libraries(tailsim_output_error_bench PRIVATE tailsim_estimation benchmark::benchmark
                                                         tailsim_options)
# tailsim_pushover_bench: a 40-run pushover battery on the reference database (goal < 1 s).
add_executable(tailsim_pushover_bench pushover_bench.cpp)
target_link_libraries(tailsim_pushover_bench PRIVATE tailsim_simulator tailsim_synthetic tailsim_aircraft
                                                     benchmark::benchmark tailsim_options)
# tailsim_vn_diagram_bench: the full V-n diagram, 5 flaps x 3 CT x 30 speeds (goal < 1 s).
add_executable(tailsim_vn_diagram_bench vn_diagram_bench.cpp)
target_link_libraries(tailsim_vn_diagram_bench PRIVATE tailsim_simulator tailsim_synthetic tailsim_aircraft
                                                       benchmark::benchmark tailsim_options)
# tailsim_tuning_bench: output-error tuning through the nonlinear simulator, 1 .. 100
# maneuvers x 20 s at 50 Hz, 20 shared + 6 per maneuver (goal: 100 in < 60 s on 2 cores).
add_executable(tailsim_tuning_bench tuning_bench.cpp)
target_link_libraries(tailsim_tuning_bench PRIVATE tailsim_workflows tailsim_test_helpers
                                                   benchmark::benchmark tailsim_options)
# tailsim_data_compatibility_bench: flight-path reconstruction of 1k .. 1M samples, time and
# peak memory (goal: 100k samples in < 10 s and < 500 MB).
add_executable(tailsim_data_compatibility_bench data_compatibility_bench.cpp)
target_link_libraries(tailsim_data_compatibility_bench PRIVATE tailsim_estimation
                                                              tailsim_test_helpers
                                                              benchmark::benchmark tailsim_options)
# tailsim_risk_bench: Monte Carlo risk samples/s (40-point battery) on 1 and 2 threads, and
# one database realisation; MPI ranks: scripts/risk_mpi_bench.sh.
add_executable(tailsim_risk_bench risk_bench.cpp)
target_link_libraries(tailsim_risk_bench PRIVATE tailsim_workflows benchmark::benchmark
                                                 tailsim_options)
