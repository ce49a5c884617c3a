# A plugin built outside the relact source tree against the installed package.
cmake_minimum_required(VERSION 3.22)
project(external_plugin LANGUAGES CXX)
find_package(relact REQUIRED)
relact_add_activity(Greeter SOURCES Greeter.cpp)
