# Fails when a source file includes a header of a module it may not use.
# The allowed graph (docs/architecture.md):
#   core <- flight_data <- estimation;  core <- windtunnel_data <- database_builder;
#   core <- simulator;  core <- report;
#   synthetic uses the domain modules (core, flight_data, estimation, windtunnel_data,
#   database_builder, simulator); workflows uses those and synthetic and report;
#   app uses everything. Nothing may include app, nothing below workflows workflows.
# (The per-module include roots, cmake/TailsimModule.cmake, make the compiler enforce the
# same graph through the link dependencies; this check states it and catches a dependency
# a CMakeLists.txt adds that the graph does not allow.)
set(allowed_core "core")
set(allowed_flight_data "core;flight_data")
set(allowed_estimation "core;flight_data;estimation")
set(allowed_windtunnel_data "core;windtunnel_data")
set(allowed_database_builder "core;windtunnel_data;database_builder")
set(allowed_simulator "core;simulator")
set(allowed_report "core;report")
set(allowed_synthetic "core;flight_data;estimation;windtunnel_data;database_builder;simulator;synthetic")
set(allowed_workflows "core;flight_data;estimation;windtunnel_data;database_builder;simulator;report;synthetic;workflows")
set(modules core flight_data estimation windtunnel_data database_builder simulator report
    synthetic workflows app)
set(failures "")
foreach(module core flight_data estimation windtunnel_data database_builder simulator report
               synthetic workflows)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${module}/*.h" "${SOURCE_DIR}/${module}/*.cpp")
  foreach(src ${sources})
    if(src MATCHES "/test/")
      continue()  # a module's tests may use test helpers of other modules' public API
    endif()
    file(STRINGS "${src}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^/\"]+)/.*" "\\1" used "${line}")
      list(FIND modules "${used}" is_module)
      if(is_module GREATER -1)
        list(FIND allowed_${module} "${used}" ok)
        if(ok EQUAL -1)
          string(APPEND failures "\n  ${src}: ${module} may not include ${used} (${line})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "module dependency rule broken:${failures}")
endif()
message(STATUS "module dependencies: every include points the allowed way")
