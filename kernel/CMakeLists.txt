# kernel/common: errors shared by every part; relational: facts and rules; world: Simbody;
# share: the Cyclone DDS fact bridge; core: scheduler, loader, scenario; cli: the relact command.
# Each library exposes only its own headers (docs/architecture.md): its include root in the build
# tree holds a single link, <root>/<part> -> kernel/<part>, so "world/SimWorld.h" resolves only in
# targets that link relact::world, and the link graph is the layering. Sources keep their paths.
set(RELACT_INCLUDE_ROOTS ${CMAKE_BINARY_DIR}/include-roots)
function(relact_kernel_include_root target part)
  set(root ${RELACT_INCLUDE_ROOTS}/${part})
  file(MAKE_DIRECTORY ${root})
  set(target_dir ${PROJECT_SOURCE_DIR}/kernel/${part})
  set(current "")
  if(IS_SYMLINK ${root}/${part})
    file(READ_SYMLINK ${root}/${part} current)
  endif()
  if(NOT current STREQUAL target_dir)  # new, or a build tree configured from another clone
    file(REMOVE ${root}/${part})
    file(CREATE_LINK ${target_dir} ${root}/${part} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()

add_library(relact_common INTERFACE)
relact_kernel_include_root(relact_common common)
target_link_libraries(relact_common INTERFACE relact::sdk)  # InputError is the SDK's

foreach(part relational planning world share isolation record core cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
