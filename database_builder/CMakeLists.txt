# tailsim_database_builder: 2-D -> 3-D tail, downwash, separation, publishing.
# Uses windtunnel_data and core.
add_library(tailsim_database_builder STATIC
  tail_3d_correction.cpp
  downwash.cpp
  downwash_gradient.cpp
  estimated_totals.cpp
  tail_tables_from_sections.cpp
  tail_share.cpp
  lift_extension.cpp
  drag_polar.cpp
  database_build.cpp
  build_envelope.cpp
  estimated_totals_csv.cpp
  semantic_version.cpp
  published_database.cpp
  registry_lock.cpp
  registry.cpp
  registry_gc.cpp
  registry_path.cpp
  database_tables.cpp
  same_tables.cpp
  table_diff.cpp
  table_digest.cpp
  acceptance_record.cpp
  lineage.cpp
  truth_recovery.cpp
  jsbsim_export.cpp
  jsbsim_aircraft.cpp
  csv_export.cpp
  mat_export.cpp
)
find_package(OpenSSL REQUIRED)
tailsim_module(tailsim_database_builder database_builder)
target_link_libraries(tailsim_database_builder
  PUBLIC tailsim_windtunnel_data tailsim_core nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto fmt::fmt PkgConfig::MATIO)

