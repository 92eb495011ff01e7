# tailsim_module(<target> <folder> [NO_INSTALL]): one module library's include root and
# installation.
# The include root (in the build tree) holds only <folder>/, so `#include "<folder>/x.h"`
# resolves for the module and for what links it, and a file that includes a module its
# target does not link fails to compile: CMake enforces the layering of docs/architecture.md.
# Installed, the headers sit in <prefix>/include/tailsim/<folder>/ and the library joins
# the tailsimTargets export set (tailsimConfig.cmake, find_package(tailsim)).
include(GNUInstallDirs)

function(tailsim_module target folder)
  cmake_parse_arguments(ARG "NO_INSTALL" "" "" ${ARGN})
  set(root "${PROJECT_BINARY_DIR}/include_roots/${folder}")
  if(NOT IS_SYMLINK "${root}/${folder}")
    file(MAKE_DIRECTORY "${root}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${root}/${folder}" SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${root}>)
    return()
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tailsim>)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:tailsim_options>)
  if(ARG_NO_INSTALL)
    return()
  endif()
  string(REPLACE "tailsim_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  add_library(tailsim::${export_name} ALIAS ${target})
  install(TARGETS ${target} EXPORT tailsimTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${folder}/"
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tailsim/${folder}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "test" EXCLUDE PATTERN "tools" EXCLUDE)
endfunction()
