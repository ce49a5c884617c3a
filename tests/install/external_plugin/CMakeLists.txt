# A plugin built outside the relact source tree against the installed package, with a suite on
# the installed harness (relact::testing).
cmake_minimum_required(VERSION 3.22)
project(external_plugin LANGUAGES CXX)
find_package(relact REQUIRED COMPONENTS testing)
relact_add_activity(Greeter SOURCES Greeter.cpp)

enable_testing()
relact_add_activity_tests(Greeter SOURCES GreeterTests.cpp ISOLATED)
