# Stands in for relact's source tree: it gives the generated plugin folders what plugins/ gives
# them there (relact::sdk and relact::testing as targets, relact_add_activity,
# RELACT_BUILD_TESTS, RELACT_PLUGIN_OUTPUT_DIR) before add_subdirectory, so the generated
# CMakeLists takes its in-tree branch. The targets come from the build tree's package.
cmake_minimum_required(VERSION 3.22)
project(in_tree_wrapper LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(relact REQUIRED COMPONENTS testing)
set(RELACT_BUILD_TESTS ON)
set(RELACT_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/lib/relact/plugins")
enable_testing()
# The templates must compile warning-free, as relact's own code does.
add_compile_options(-Wall -Wextra -Werror)
# PLUGINS_DIR: the folder standing in for plugins/; GENERATED_PLUGINS: its subfolders to build.
foreach(plugin ${GENERATED_PLUGINS})
  add_subdirectory(${PLUGINS_DIR}/${plugin} ${CMAKE_BINARY_DIR}/plugins/${plugin})
endforeach()
