# The fuzzing harness (docs/fuzzing.md): one libFuzzer target per reader of user files.
# With TAILSIM_FUZZ (the fuzz preset, clang) each is a libFuzzer executable; otherwise each
# is a replay program that the test suite runs over the seed corpus and the regression
# files (fuzz/corpus/<target>/, fuzz/regressions/<target>/).
set(fuzz_targets
  "fuzz_maneuver_csv|tailsim_flight_data"
  "fuzz_sidpac_mat|tailsim_flight_data"
  "fuzz_campaign_h5|tailsim_flight_data"
  "fuzz_database_h5|tailsim_core"
  "fuzz_section_csv|tailsim_windtunnel_data"
  "fuzz_totals_csv|tailsim_database_builder"
  "fuzz_build_toml|tailsim_workflows"
  "fuzz_sim_case_toml|tailsim_workflows"
  "fuzz_pipeline_toml|tailsim_workflows")

foreach(entry IN LISTS fuzz_targets)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  if(TAILSIM_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${library} tailsim_options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  elseif(TAILSIM_BUILD_TESTS)
    add_executable(${name}_replay ${name}.cpp replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ${library} tailsim_options)
    add_test(NAME ${name}_replay
             COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
endforeach()
