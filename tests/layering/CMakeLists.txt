# The layering of docs/architecture.md, held by tests.
# layering.includes: every C++ file's includes against the rules (SDK: standard library, Eigen
# and relact/ only; plugins: the SDK only; Simbody, Cyclone, MCAP and yaml-cpp in their parts),
# after a self-test on planted violations.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.includes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})

# layering.roots: each kernel library exposes only its own headers (kernel/CMakeLists.txt), so a
# probe linking a lower part cannot include an upper or sibling part's header.
set(probes)
foreach(probe "relational|relact::relational|world/SimWorld.h|blind"
              "world|relact::world|core/Kernel.h|blind"
              "planning|relact::planning|share/FactBridge.h|blind"
              "plugin|relact::sdk|relational/Fact.h|blind"
              "world_self|relact::world|world/SimWorld.h|sees")
  string(REPLACE "|" ";" fields "${probe}")
  list(GET fields 0 name)
  list(GET fields 1 library)
  list(GET fields 2 header)
  list(GET fields 3 expect)
  set(target layering_probe_${name})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL IncludeProbe.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_compile_definitions(${target} PRIVATE PROBE_HEADER="${header}")
  list(APPEND probes "${target}|${header}|${expect}")
endforeach()
list(JOIN probes "," probe_list)
add_test(NAME layering.roots
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPROBES=${probe_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/ProbeIncludeRoots.cmake)
set_tests_properties(layering.roots PROPERTIES TIMEOUT 300)

# layering.test_names: ctest names area.topic (plugin.<Type>.topic), test files <Topic>Tests.cpp.
add_test(NAME layering.test_names
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.py
          ${CMAKE_CTEST_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
