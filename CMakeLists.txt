# tailsim: flight-test data in, validated and versioned aerodynamic database out.
# Module graph (arrows point at what a module may use; never the other way):
#   core <- flight_data <- estimation
#   core <- windtunnel_data <- database_builder
#   core <- simulator
#   database_builder, simulator <- aircraft (one aircraft's definition)
#   core <- report (figures and HTML reports)
#   synthetic (tailsim's own data) uses the domain modules above;
#   workflows (the user's jobs) uses all of them; app (the command line) uses workflows.
# Each module has its own include root (cmake/TailsimModule.cmake), so CMake enforces it.
cmake_minimum_required(VERSION 3.25)
project(tailsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TAILSIM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(TAILSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TAILSIM_BUILD_TESTS "Build the test suite" ON)
option(TAILSIM_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(TAILSIM_FUZZ "Build the libFuzzer targets (clang; fuzz preset, docs/fuzzing.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TailsimOptions)
include(TailsimModule)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)  # flight_data inflates miCOMPRESSED .mat elements to check them
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

# The NASA Twin Otter flight data sits beside every checkout; tests that need it
# skip (exit code 77) when it is absent.
set(TAILSIM_NASA_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/nasa-twin-otter"
    CACHE PATH "Folder of the real NASA Twin Otter maneuvers (read-only, never copied)")

include(TailsimGitVersion)

add_subdirectory(core)
add_subdirectory(flight_data)
add_subdirectory(estimation)
add_subdirectory(windtunnel_data)
add_subdirectory(database_builder)
add_subdirectory(simulator)
add_subdirectory(aircraft)
add_subdirectory(report)
add_subdirectory(synthetic)
add_subdirectory(workflows)
add_subdirectory(app)
include(TailsimInstall)

# The shared test helpers (tests/*.h, included as "tests/x.h"), for tests and benchmarks.
add_library(tailsim_test_helpers INTERFACE)
tailsim_module(tailsim_test_helpers tests NO_INSTALL)

if(TAILSIM_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  include(TailsimTesting)
  add_subdirectory(core/test)
  add_subdirectory(flight_data/test)
  add_subdirectory(estimation/test)
  add_subdirectory(simulator/test)
  add_subdirectory(aircraft/test)
  add_subdirectory(windtunnel_data/test)
  add_subdirectory(database_builder/test)
  add_subdirectory(report/test)
  add_subdirectory(synthetic/test)
  add_subdirectory(workflows/test)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)

if(TAILSIM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: the bench target is not built")
  endif()
endif()
