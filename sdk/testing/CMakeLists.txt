# The test harness for plugin suites: a real kernel behind a header of standard types.
add_library(relact_testing STATIC Harness.cpp)
add_library(relact::testing ALIAS relact_testing)
target_include_directories(relact_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(relact_testing PUBLIC relact::sdk doctest::doctest PRIVATE relact::kernel)
