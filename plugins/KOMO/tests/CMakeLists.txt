add_executable(test_komo test_komo.cpp)
target_link_libraries(test_komo PRIVATE komo_core doctest::doctest)
target_include_directories(test_komo PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(test_komo PRIVATE
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo")
add_test(NAME KOMO COMMAND test_komo)
