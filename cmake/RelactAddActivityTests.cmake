# relact_add_activity_tests(NAME SOURCES src... [PLUGINS other...] [LIBRARIES lib...]
#                           [DEFINITIONS def...] [EXECUTABLE exe] [TEST_NAME test] [ISOLATED])
# Builds the doctest suite of the activity plugin NAME (made by relact_add_activity) against the
# SDK's test harness, relact::testing, and registers it with ctest as plugin.NAME.
#  - NAME and every target in PLUGINS reach the suite as <UPPER-CASE NAME>_PLUGIN, the path of
#    the built .so (TIMER_PLUGIN for Timer), and are built before it;
#  - the executable is NAME_tests unless EXECUTABLE says otherwise; the suite defines its own
#    main (DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN) as the templates do;
#  - ISOLATED also registers the ctest plugin.NAME.isolated: the same suite with every activity
#    in a relact-worker process (RELACT_ISOLATE=all, docs/isolation.md).
function(relact_add_activity_tests NAME)
  cmake_parse_arguments(ARG "ISOLATED" "EXECUTABLE;TEST_NAME"
                        "SOURCES;PLUGINS;LIBRARIES;DEFINITIONS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "relact_add_activity_tests(${NAME}): no SOURCES given")
  endif()
  if(NOT TARGET relact::testing)
    message(FATAL_ERROR "relact_add_activity_tests(${NAME}): relact::testing does not exist "
                        "(find_package(relact COMPONENTS testing); it needs doctest)")
  endif()
  if(NOT ARG_EXECUTABLE)
    set(ARG_EXECUTABLE ${NAME}_tests)
  endif()
  if(NOT ARG_TEST_NAME)
    set(ARG_TEST_NAME plugin.${NAME})
  endif()
  add_executable(${ARG_EXECUTABLE} ${ARG_SOURCES})
  target_link_libraries(${ARG_EXECUTABLE} PRIVATE relact::testing ${ARG_LIBRARIES})
  if(NOT TARGET ${NAME})
    message(FATAL_ERROR "relact_add_activity_tests(${NAME}): no plugin target '${NAME}' "
                        "(make it with relact_add_activity first)")
  endif()
  # The PLUGINS may be defined later in the tree (ContactSensor's suite loads Control).
  foreach(plugin ${NAME} ${ARG_PLUGINS})
    string(TOUPPER ${plugin} upper)
    target_compile_definitions(${ARG_EXECUTABLE} PRIVATE ${upper}_PLUGIN="$<TARGET_FILE:${plugin}>")
    add_dependencies(${ARG_EXECUTABLE} ${plugin})
  endforeach()
  if(ARG_DEFINITIONS)
    target_compile_definitions(${ARG_EXECUTABLE} PRIVATE ${ARG_DEFINITIONS})
  endif()
  add_test(NAME ${ARG_TEST_NAME} COMMAND ${ARG_EXECUTABLE})
  if(ARG_ISOLATED)
    add_test(NAME ${ARG_TEST_NAME}.isolated COMMAND ${ARG_EXECUTABLE})
    set_tests_properties(${ARG_TEST_NAME}.isolated PROPERTIES ENVIRONMENT RELACT_ISOLATE=all)
    if(TARGET relact-worker)  # inside relact's own tree; an installed relact has its worker
      add_dependencies(${ARG_EXECUTABLE} relact-worker)
    endif()
  endif()
endfunction()
