# A plugin built outside the relact source tree against the installed package, with a suite on
# the installed harness (relact::testing).
cmake_minimum_required(VERSION 3.22)
project(external_plugin LANGUAGES CXX)
find_package(relact REQUIRED COMPONENTS testing)
relact_add_activity(Greeter SOURCES Greeter.cpp)

enable_testing()
add_executable(Greeter_tests GreeterTests.cpp)
target_link_libraries(Greeter_tests PRIVATE relact::testing)
target_compile_definitions(Greeter_tests PRIVATE GREETER_PLUGIN="$<TARGET_FILE:Greeter>")
add_dependencies(Greeter_tests Greeter)
add_test(NAME plugin.Greeter COMMAND Greeter_tests)
