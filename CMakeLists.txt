cmake_minimum_required(VERSION 3.22)
project(relact VERSION 0.1.0 LANGUAGES CXX)

# Simbody 3.7's headers do not compile as C++20 with GCC 12 (SPEC §6): the project is C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(RELACT_BUILD_TESTS "Build the test suites" ON)
option(RELACT_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(RELACT_TSAN "Build with ThreadSanitizer" OFF)
option(RELACT_ASAN "Build with AddressSanitizer and UBSan" OFF)
# libFuzzer targets in fuzz/ (clang only): every library they link is instrumented for coverage
# and built with ASan + UBSan; a UBSan report stops the run like a crash.
option(RELACT_FUZZ "Build the libFuzzer targets in fuzz/ (clang, ASan + UBSan)" OFF)
if(RELACT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RELACT_FUZZ needs clang (CXX=clang++-14); see fuzz/run.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
  enable_testing()  # the targets' smoke runs (fuzz/CMakeLists.txt), also without the suites
endif()
if(RELACT_TSAN AND RELACT_ASAN)
  message(FATAL_ERROR "RELACT_TSAN and RELACT_ASAN cannot be combined")
endif()
if(RELACT_TSAN)
  add_compile_options(-fsanitize=thread -g -O1)
  add_link_options(-fsanitize=thread)
  set(RELACT_SANITIZER_FLAGS -fsanitize=thread)  # for the package's users (relactConfig.cmake)
endif()
if(RELACT_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
  set(RELACT_SANITIZER_FLAGS -fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

include(GNUInstallDirs)
# The build tree has the installed layout: bin/relact, lib/relact/plugins/*.so.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(RELACT_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/lib/relact/plugins")
# Fixed (not CMAKE_INSTALL_LIBDIR): the installed relact finds them at ../lib/relact/plugins.
set(RELACT_PLUGIN_INSTALL_DIR "lib/relact/plugins")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Qhull REQUIRED)  # convex hulls of collision meshes (kernel/world)
find_package(Threads REQUIRED)
if(RELACT_BUILD_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
else()
  find_package(doctest QUIET)  # the plugin test harness is built (and installed) when found
endif()

include(cmake/RelactAddActivity.cmake)

# Third-party robot descriptions (the KUKA iiwa with and without its STL meshes) that tests load
# when present beside the clone; a test that needs them reports itself skipped when absent.
set(RELACT_THIRD_PARTY_ROBOTS "${PROJECT_SOURCE_DIR}/../shared/robots" CACHE PATH
    "Folder with third-party robot descriptions for tests (kuka_iiwa/, kuka_iiwa_meshes/)")

add_subdirectory(sdk)
add_subdirectory(kernel)
add_subdirectory(plugins)
add_subdirectory(python)
add_subdirectory(fuzz)
if(RELACT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RELACT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/RelactInstall.cmake)
