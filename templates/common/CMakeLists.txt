# The @NAME@ activity plugin, made by `relact new-activity`. It builds in two places:
#  - inside the relact source tree as plugins/@NAME@/, where relact::sdk, relact::testing and
#    relact_add_activity already exist;
#  - on its own against an installed relact:
#      cmake -S . -B build -DCMAKE_PREFIX_PATH=<relact prefix> && cmake --build build
#      ctest --test-dir build
cmake_minimum_required(VERSION 3.22)
if(NOT TARGET relact::sdk)
  project(@NAME@ LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  add_compile_options(-Wall -Wextra)
  option(RELACT_BUILD_TESTS "Build the doctest suite of @NAME@" ON)
  if(RELACT_BUILD_TESTS)
    find_package(relact REQUIRED COMPONENTS testing)
    enable_testing()
  else()
    find_package(relact REQUIRED)
  endif()
endif()

relact_add_activity(@NAME@ SOURCES @NAME@.cpp)

if(RELACT_BUILD_TESTS)
  # plugin.@NAME@, and plugin.@NAME@.isolated with the activity in a relact-worker process.
  relact_add_activity_tests(@NAME@ SOURCES tests/@NAME@Tests.cpp ISOLATED)
endif()
