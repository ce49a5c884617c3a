# kernel/common: errors shared by every part; relational: facts and rules; world: Simbody;
# share: the Cyclone DDS fact bridge; core: scheduler, loader, scenario; cli: the relact command.
add_library(relact_common INTERFACE)
target_include_directories(relact_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(relact_common INTERFACE relact::sdk)  # InputError is the SDK's

foreach(part relational planning world share isolation record core cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
