# relact_add_activity(NAME SOURCES src... [LIBRARIES lib...] [OUTPUT_DIRECTORY dir] [NO_INSTALL])
# Builds an activity plugin: a MODULE library NAME.so linked to relact::sdk, with hidden
# visibility and -fno-gnu-unique so that hot reload can really unload it (docs/hot-reload.md).
function(relact_add_activity NAME)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "relact_add_activity(${NAME}): no SOURCES given")
  endif()
  add_library(${NAME} MODULE ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE relact::sdk ${ARG_LIBRARIES})
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(DEFINED RELACT_PLUGIN_OUTPUT_DIR)
      set(ARG_OUTPUT_DIRECTORY "${RELACT_PLUGIN_OUTPUT_DIR}")
    else()
      set(ARG_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    endif()
  endif()
  set_target_properties(${NAME} PROPERTIES
    PREFIX "" OUTPUT_NAME "${NAME}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  target_compile_options(${NAME} PRIVATE -fno-gnu-unique)
  if(NOT ARG_NO_INSTALL AND DEFINED RELACT_PLUGIN_INSTALL_DIR)
    install(TARGETS ${NAME} LIBRARY DESTINATION "${RELACT_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()

# relact_add_activity_tests(), the suite of such a plugin on the SDK's test harness.
include("${CMAKE_CURRENT_LIST_DIR}/RelactAddActivityTests.cmake")
