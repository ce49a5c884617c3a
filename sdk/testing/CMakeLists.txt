# The test harness for plugin suites: a real kernel behind a header of standard types.
# A shared library with the kernel linked in and hidden, so that the installed package can give
# out-of-tree plugin suites the same harness (find_package(relact COMPONENTS testing)) without
# exporting the kernel's internals.
add_library(relact_testing SHARED Harness.cpp BundledPlugins.cpp)
add_library(relact::testing ALIAS relact_testing)
target_include_directories(relact_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(relact_testing PUBLIC relact::sdk doctest::doctest PRIVATE relact::kernel)
# Only relact::testing::Harness leaves the library: the kernel's symbols (from static archives)
# stay local, so a suite that also links relact::kernel gets no clashes.
target_link_options(relact_testing PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(relact_testing PROPERTIES EXPORT_NAME testing OUTPUT_NAME relact_testing
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Where the bundled plugins are, seen from the library's own folder, in the build tree and in an
# installation (lib/relact/plugins is fixed, CMAKE_INSTALL_LIBDIR may be lib/<multiarch>).
file(RELATIVE_PATH installed_plugins_from_lib "/prefix/${CMAKE_INSTALL_LIBDIR}"
  "/prefix/${RELACT_PLUGIN_INSTALL_DIR}")
file(RELATIVE_PATH build_plugins_from_lib "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  "${RELACT_PLUGIN_OUTPUT_DIR}")
target_compile_definitions(relact_testing PRIVATE
  RELACT_TESTING_INSTALLED_PLUGINS="${installed_plugins_from_lib}"
  RELACT_TESTING_BUILD_PLUGINS="${build_plugins_from_lib}")

install(TARGETS relact_testing EXPORT relactTestingTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/relact/testing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/relact)
