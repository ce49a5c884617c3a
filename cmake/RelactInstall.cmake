include(CMakePackageConfigHelpers)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/include/relact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS relact_sdk EXPORT relactTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT relactTargets NAMESPACE relact:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/relact)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/relactConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/relactConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/relact)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/relactConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/relactConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/relactConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/RelactAddActivity.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/relact)
