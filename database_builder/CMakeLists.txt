# tailsim_database_builder: 2-D -> 3-D tail, downwash, separation, publishing.
# Uses windtunnel_data and core.
add_library(tailsim_database_builder STATIC
  tail_3d_correction.cpp
  downwash.cpp
  reference_twin_otter.cpp
  estimated_totals.cpp
  tail_tables_from_sections.cpp
  tail_share.cpp
  lift_extension.cpp
  drag_polar.cpp
  database_build.cpp
  estimated_totals_csv.cpp
  sha256.cpp
  semantic_version.cpp
  published_database.cpp
  registry_lock.cpp
  registry.cpp
  table_diff.cpp
  truth_recovery.cpp
  jsbsim_export.cpp
)
find_package(OpenSSL REQUIRED)
target_link_libraries(tailsim_database_builder
  PUBLIC tailsim_windtunnel_data tailsim_core tailsim_options nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto fmt::fmt)

# Regenerates data/campaigns/reference_totals.csv (docs/database-build.md).
add_executable(tailsim_write_reference_totals tools/write_reference_totals.cpp)
target_link_libraries(tailsim_write_reference_totals PRIVATE tailsim_database_builder)
