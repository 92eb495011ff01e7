# Cross-module tests: the command-line contract and the module dependency rule.
tailsim_add_test(NAME cli_test
  SOURCES cli_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>"
  TAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test tailsim)

tailsim_add_nasa_test(NAME cli_nasa_test
  SOURCES cli_nasa_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_nasa_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_nasa_test tailsim)

tailsim_add_test(NAME cli_estimate_test
  SOURCES cli_estimate_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_estimate_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_estimate_test tailsim)

tailsim_add_nasa_test(NAME cli_estimate_nasa_test
  SOURCES cli_estimate_nasa_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_estimate_nasa_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_estimate_nasa_test tailsim)

add_test(NAME module_dependencies
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/tests/check_module_dependencies.cmake)

tailsim_add_test(NAME cli_build_test
  SOURCES cli_build_test.cpp
  LIBS tailsim_database_builder tailsim_simulator tailsim_aircraft nlohmann_json::nlohmann_json)
target_compile_definitions(cli_build_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_build_test tailsim)
tailsim_add_test(NAME cli_pipeline_test
  SOURCES cli_pipeline_test.cpp
  LIBS tailsim_database_builder nlohmann_json::nlohmann_json)
target_compile_definitions(cli_pipeline_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_pipeline_test tailsim)
tailsim_add_test(NAME cli_trainer_pipeline_test
  SOURCES cli_trainer_pipeline_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_trainer_pipeline_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_trainer_pipeline_test tailsim)
tailsim_add_test(NAME cli_trim_test
  SOURCES cli_trim_test.cpp
  LIBS tailsim_simulator tailsim_aircraft nlohmann_json::nlohmann_json)
target_compile_definitions(cli_trim_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_trim_test tailsim)
tailsim_add_test(NAME cli_sim_test
  SOURCES cli_sim_test.cpp
  LIBS tailsim_workflows nlohmann_json::nlohmann_json)
target_compile_definitions(cli_sim_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_sim_test tailsim)
find_package(LibXml2 REQUIRED)
tailsim_add_test(NAME cli_db_test
  SOURCES cli_db_test.cpp
  LIBS tailsim_simulator tailsim_aircraft nlohmann_json::nlohmann_json LibXml2::LibXml2)
target_compile_definitions(cli_db_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_db_test tailsim)
tailsim_add_nasa_test(NAME cli_estimate_oe_nasa_test
  SOURCES cli_estimate_oe_nasa_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_estimate_oe_nasa_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_estimate_oe_nasa_test tailsim)
tailsim_add_test(NAME cli_pushover_test
  SOURCES cli_pushover_test.cpp
  LIBS tailsim_simulator tailsim_aircraft tailsim_synthetic nlohmann_json::nlohmann_json)
target_compile_definitions(cli_pushover_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_pushover_test tailsim)

tailsim_add_test(NAME campaign_estimation_test
  SOURCES campaign_estimation_test.cpp
  LIBS tailsim_workflows tailsim_simulator)

tailsim_add_test(NAME cli_campaign_test
  SOURCES cli_campaign_test.cpp
  LIBS tailsim_database_builder nlohmann_json::nlohmann_json)
target_compile_definitions(cli_campaign_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_campaign_test tailsim)
find_package(tomlplusplus REQUIRED)
tailsim_add_test(NAME campaign_generator_test
  SOURCES campaign_generator_test.cpp
  LIBS tailsim_workflows nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_definitions(campaign_generator_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(campaign_generator_test tailsim)
tailsim_add_test(NAME trainer_campaign_test
  SOURCES trainer_campaign_test.cpp
  LIBS tailsim_workflows)
target_compile_definitions(trainer_campaign_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(trainer_campaign_test tailsim)
tailsim_add_test(NAME cli_vn_test
  SOURCES cli_vn_test.cpp
  LIBS tailsim_simulator tailsim_aircraft tailsim_synthetic nlohmann_json::nlohmann_json)
target_compile_definitions(cli_vn_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_vn_test tailsim)
tailsim_add_test(NAME tune_test
  SOURCES tune_test.cpp
  LIBS tailsim_workflows Ceres::ceres)
tailsim_add_test(NAME cli_tune_test
  SOURCES cli_tune_test.cpp
  LIBS tailsim_workflows nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tune_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>"
  TAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tune_test tailsim)
tailsim_add_test(NAME replay_record_test
  SOURCES replay_record_test.cpp
  LIBS tailsim_workflows)
tailsim_add_nasa_test(NAME cli_nasa_pipeline_test
  SOURCES cli_nasa_pipeline_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_nasa_pipeline_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_nasa_pipeline_test tailsim)

tailsim_add_test(NAME cli_disk_full_test
  SOURCES cli_disk_full_test.cpp
  LIBS tailsim_simulator tailsim_aircraft tailsim_synthetic)
target_compile_definitions(cli_disk_full_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>"
  TAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_disk_full_test tailsim)
tailsim_add_test(NAME cli_lineage_test
  SOURCES cli_lineage_test.cpp
  LIBS tailsim_workflows nlohmann_json::nlohmann_json)
target_compile_definitions(cli_lineage_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_lineage_test tailsim)
tailsim_add_test(NAME cli_envelope_test
  SOURCES cli_envelope_test.cpp
  LIBS tailsim_workflows nlohmann_json::nlohmann_json)
target_compile_definitions(cli_envelope_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_envelope_test tailsim)
# The pipeline report in headless Chromium (skips without it).
tailsim_add_test(NAME report_browser_test
  SOURCES report_browser_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(report_browser_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(report_browser_test tailsim)

tailsim_add_nasa_test(NAME cli_estimate_fd_nasa_test
  SOURCES cli_estimate_fd_nasa_test.cpp
  LIBS tailsim_flight_data nlohmann_json::nlohmann_json)
target_compile_definitions(cli_estimate_fd_nasa_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_estimate_fd_nasa_test tailsim)
# docs/cli.md and the README against every command's --help.
tailsim_add_test(NAME cli_reference_test
  SOURCES cli_reference_test.cpp)
target_compile_definitions(cli_reference_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_reference_test tailsim)
tailsim_add_test(NAME cli_risk_test
  SOURCES cli_risk_test.cpp
  LIBS tailsim_workflows nlohmann_json::nlohmann_json)
target_compile_definitions(cli_risk_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_risk_test tailsim)
# tailsim risk under mpirun -n 1, 2, 3 against the threaded run, byte for byte.
add_test(NAME cli_risk_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/risk_mpi_test.sh
                                   $<TARGET_FILE:tailsim>)
set_tests_properties(cli_risk_mpi PROPERTIES SKIP_RETURN_CODE 77)
# --aircraft FILE under the commands (docs/aircraft.md): doubled Iyy halves the first step's q.
tailsim_add_test(NAME cli_aircraft_test
  SOURCES cli_aircraft_test.cpp
  LIBS tailsim_simulator nlohmann_json::nlohmann_json)
target_compile_definitions(cli_aircraft_test PRIVATE TAILSIM_EXE="$<TARGET_FILE:tailsim>")
add_dependencies(cli_aircraft_test tailsim)
