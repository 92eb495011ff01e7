# Unit tests of tailsim_database_builder (tailsim_add_test).
tailsim_add_test(NAME database_builder_test
  SOURCES tail_3d_correction_test.cpp downwash_test.cpp
  LIBS tailsim_database_builder)

# The build checked through the simulator's build-up and trim (tests may link simulator).
tailsim_add_test(NAME database_build_test
  SOURCES database_build_test.cpp estimated_totals_csv_test.cpp downwash_gradient_test.cpp
  LIBS tailsim_database_builder tailsim_simulator tailsim_synthetic)
# Publishing: SHA-256, versions, published files, the registry. Candidate files come from
# the simulator's linear database (tests may link the simulator; the library does not).
tailsim_add_test(NAME publishing_test
  SOURCES semantic_version_test.cpp registry_test.cpp table_diff_test.cpp
    truth_recovery_test.cpp table_export_test.cpp
  LIBS tailsim_database_builder tailsim_simulator tailsim_synthetic nlohmann_json::nlohmann_json
    PkgConfig::MATIO)

# JSBSim export, read back with libxml2 and compared with the simulator's build-up.
find_package(LibXml2 REQUIRED)
tailsim_add_test(NAME jsbsim_export_test
  SOURCES jsbsim_export_test.cpp
  LIBS tailsim_database_builder tailsim_simulator LibXml2::LibXml2)
