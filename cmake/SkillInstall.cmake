# Install rules so that another CMake project can find_package(skill_harness) and link skill::dmp etc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(skill_libs GLOBAL PROPERTY SKILL_LIBRARIES)
install(TARGETS ${skill_libs} EXPORT skill_harnessTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS harness RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT skill_harnessTargets NAMESPACE skill:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skill_harness)
configure_package_config_file(cmake/skill_harnessConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/skill_harnessConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skill_harness)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/skill_harnessConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skill_harnessConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/skill_harnessConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skill_harness)
