# Recording and replay (docs/viewer.md): the MCAP files of runs read back by relact's reader and
# compared with what the kernel had at each tick, the run's event log and its final state; a
# killed run; and, when node and Chromium are there, the viewer's browser test and an
# independent reader (@mcap/core).
add_executable(record_tests RecordTests.cpp ReplayCommandTests.cpp SceneGeometryTests.cpp
  ${PROJECT_SOURCE_DIR}/tests/kernel/Subprocess.cpp)
target_include_directories(record_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kernel)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(record_tests PRIVATE relact::kernel relact::record doctest::doctest
  nlohmann_json::nlohmann_json)
target_compile_definitions(record_tests PRIVATE
  RELACT_BINARY="$<TARGET_FILE:relact>"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(record_tests relact KOMO runTrajectory Timer Control)
add_test(NAME record.runs COMMAND record_tests)

# The viewer's node tests report 77 (skipped) without node, its npm packages or Chromium.
find_program(RELACT_NODE node)
set(viewer_args --relact $<TARGET_FILE:relact> --source ${PROJECT_SOURCE_DIR}
    --robots ${RELACT_THIRD_PARTY_ROBOTS})
# viewer.browser_meshes needs the third-party KUKA iiwa folders and skips without them.
foreach(test read_mcap:read-mcap browser:browser@recorded,live browser_meshes:browser@meshes)
  string(REPLACE ":" ";" parts ${test})
  list(GET parts 0 name)
  list(GET parts 1 script)
  set(extra)
  if(script MATCHES "@")
    string(REPLACE "@" ";" script_parts ${script})
    list(GET script_parts 0 script)
    list(GET script_parts 1 selection)
    set(extra --parts ${selection})
  endif()
  if(RELACT_NODE)
    add_test(NAME viewer.${name} COMMAND ${RELACT_NODE}
             ${PROJECT_SOURCE_DIR}/viewer/test/${script}.test.mjs ${viewer_args} ${extra})
  else()
    add_test(NAME viewer.${name} COMMAND sh -c "echo 'SKIPPED: node is not installed'; exit 77")
  endif()
  set_tests_properties(viewer.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
