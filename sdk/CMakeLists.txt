file(GLOB sdk_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(relact_sdk SHARED ${sdk_sources})
add_library(relact::sdk ALIAS relact_sdk)
target_include_directories(relact_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(relact_sdk PUBLIC Eigen3::Eigen Threads::Threads)
# ConfigNode reads YAML with yaml-cpp; its header does not show it, so plugins need not link it.
target_link_libraries(relact_sdk PRIVATE yaml-cpp)
target_compile_features(relact_sdk PUBLIC cxx_std_17)
set_target_properties(relact_sdk PROPERTIES EXPORT_NAME sdk OUTPUT_NAME relact_sdk
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/testing/CMakeLists.txt AND doctest_FOUND)
  add_subdirectory(testing)
endif()
