add_executable(test_kinematics test_kinematics.cpp)
target_link_libraries(test_kinematics PRIVATE relact::sdk doctest::doctest)
target_include_directories(test_kinematics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/sdk/src)
add_test(NAME kinematics COMMAND test_kinematics)
