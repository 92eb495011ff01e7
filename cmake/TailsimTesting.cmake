# tailsim_add_test(NAME <name> SOURCES <files...> LIBS <targets...>)
# One Catch2 executable; each TEST_CASE becomes a CTest test.
add_library(tailsim_catch_main OBJECT ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
target_link_libraries(tailsim_catch_main PUBLIC Catch2::Catch2 tailsim_options)
target_link_libraries(tailsim_catch_main PUBLIC tailsim_test_helpers)

function(tailsim_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE tailsim_catch_main ${ARG_LIBS} tailsim_options)
  target_compile_definitions(${ARG_NAME} PRIVATE
    TAILSIM_NASA_DATA_DIR="${TAILSIM_NASA_DATA_DIR}"
    TAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # -w NoTests: a test name CTest mangled (e.g. one with a ";") fails instead of passing empty.
  catch_discover_tests(${ARG_NAME} TEST_PREFIX "${ARG_NAME}:" EXTRA_ARGS -w NoTests)
endfunction()

# tailsim_add_nasa_test(NAME <name> SOURCES <files...> LIBS <targets...>)
# Tests on the real NASA Twin Otter data in TAILSIM_NASA_DATA_DIR. The executable's main
# exits 77 with a message when the folder is absent, and CTest reports the test skipped.
add_library(tailsim_nasa_main OBJECT ${PROJECT_SOURCE_DIR}/tests/nasa_main.cpp)
target_link_libraries(tailsim_nasa_main PUBLIC Catch2::Catch2 tailsim_options)
target_link_libraries(tailsim_nasa_main PUBLIC tailsim_test_helpers)
target_compile_definitions(tailsim_nasa_main PRIVATE
  TAILSIM_NASA_DATA_DIR="${TAILSIM_NASA_DATA_DIR}")

function(tailsim_add_nasa_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE tailsim_nasa_main ${ARG_LIBS} tailsim_options)
  target_compile_definitions(${ARG_NAME} PRIVATE
    TAILSIM_NASA_DATA_DIR="${TAILSIM_NASA_DATA_DIR}"
    TAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
