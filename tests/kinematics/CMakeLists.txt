add_executable(kinematics_tests KinematicsTests.cpp)
target_link_libraries(kinematics_tests PRIVATE relact::sdk doctest::doctest)
target_include_directories(kinematics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/sdk/src)
add_test(NAME sdk.kinematics COMMAND kinematics_tests)
