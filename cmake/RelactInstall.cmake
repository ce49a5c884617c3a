# The installed layout (docs/scenario.md) and its mirror in the build tree: <prefix>/lib/cmake/relact holds
# the package (relact::sdk, relact::testing when built, relact_add_activity and
# relact_add_activity_tests),
# <prefix>/share/relact/templates what `relact new-activity` copies.
include(CMakePackageConfigHelpers)
set(RELACT_PACKAGE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/relact)
set(RELACT_PACKAGE_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/cmake/relact)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/include/relact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS relact_sdk EXPORT relactTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT relactTargets NAMESPACE relact:: DESTINATION ${RELACT_PACKAGE_INSTALL_DIR})
export(EXPORT relactTargets NAMESPACE relact:: FILE ${RELACT_PACKAGE_BUILD_DIR}/relactTargets.cmake)
# relact::testing (sdk/testing) exists only when doctest was found; the package's config
# offers it as the component `testing`, which also needs doctest.
if(TARGET relact_testing)
  install(EXPORT relactTestingTargets NAMESPACE relact:: DESTINATION ${RELACT_PACKAGE_INSTALL_DIR})
  export(EXPORT relactTestingTargets NAMESPACE relact::
    FILE ${RELACT_PACKAGE_BUILD_DIR}/relactTestingTargets.cmake)
endif()

# Staged under CMakeFiles/, where find_package(relact) with the build tree as prefix does not look.
set(relact_package_staging ${CMAKE_BINARY_DIR}/CMakeFiles/relact-package)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/relactConfig.cmake.in
  ${relact_package_staging}/relactConfig.cmake
  INSTALL_DESTINATION ${RELACT_PACKAGE_INSTALL_DIR})
write_basic_package_version_file(${relact_package_staging}/relactConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${relact_package_staging}/relactConfig.cmake
  ${relact_package_staging}/relactConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/RelactAddActivity.cmake
  ${PROJECT_SOURCE_DIR}/cmake/RelactAddActivityTests.cmake
  DESTINATION ${RELACT_PACKAGE_INSTALL_DIR})
# The same package in the build tree, so that find_package(relact) with
# CMAKE_PREFIX_PATH=<build> works without installing (tests/templates uses it).
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/relactConfig.cmake.in
  ${RELACT_PACKAGE_BUILD_DIR}/relactConfig.cmake
  INSTALL_DESTINATION lib/cmake/relact INSTALL_PREFIX ${CMAKE_BINARY_DIR})
configure_file(${relact_package_staging}/relactConfigVersion.cmake
  ${RELACT_PACKAGE_BUILD_DIR}/relactConfigVersion.cmake COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/RelactAddActivity.cmake
  ${RELACT_PACKAGE_BUILD_DIR}/RelactAddActivity.cmake COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/RelactAddActivityTests.cmake
  ${RELACT_PACKAGE_BUILD_DIR}/RelactAddActivityTests.cmake COPYONLY)

# Templates for `relact new-activity`: copied at configure time to build/share/relact/templates
# (any edit, added or removed file re-runs the copy), installed to share/relact/templates.
set(RELACT_TEMPLATES_BUILD_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/relact/templates)
file(GLOB_RECURSE relact_template_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${relact_template_files})
file(REMOVE_RECURSE ${RELACT_TEMPLATES_BUILD_DIR})
file(MAKE_DIRECTORY ${RELACT_TEMPLATES_BUILD_DIR})
file(COPY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${RELACT_TEMPLATES_BUILD_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/relact/templates)
