# `cmake --install <build> --prefix P` installs the module libraries, their headers
# (P/include/tailsim/<module>/) and the `tailsim` program, with a CMake package:
# find_package(tailsim) then link tailsim::workflows (or any one module, e.g.
# tailsim::simulator). examples/ is a program built that way.
include(CMakePackageConfigHelpers)
install(EXPORT tailsimTargets NAMESPACE tailsim::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tailsim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tailsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tailsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tailsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tailsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tailsimConfig.cmake
              ${PROJECT_BINARY_DIR}/tailsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tailsim)
