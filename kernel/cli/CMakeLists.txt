find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

add_executable(relact main.cpp Commands.cpp CommandLine.cpp NewActivityCommand.cpp PlanCommand.cpp
  ScenarioOptions.cpp
  ShellCommand.cpp ShellInterpreter.cpp ShellOutput.cpp ShellPipeReader.cpp ShellReadline.cpp
  ShellScenarioWatch.cpp ShellSession.cpp ShellTimelineFilter.cpp
  RecordOption.cpp ReplayCommand.cpp ViewCommand.cpp HttpServer.cpp RecordingFeed.cpp)
target_link_libraries(relact PRIVATE relact::kernel relact::planning PkgConfig::READLINE)
relact_kernel_include_root(relact cli)
# relact view serves the page from the source tree unless installed (share/relact/viewer).
target_compile_definitions(relact PRIVATE RELACT_VIEWER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/viewer")
# `relact check` reads the bundled activities' input files with their own readers.
target_sources(relact PRIVATE ActivityInputCheck.cpp
  ${PROJECT_SOURCE_DIR}/plugins/runTrajectory/TrajectoryReader.cpp)
target_include_directories(relact PRIVATE ${PROJECT_SOURCE_DIR}/plugins/runTrajectory)
target_link_libraries(relact PRIVATE komo_core)
install(TARGETS relact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The viewer page and three.js (when `npm ci` ran in viewer/) for the installed relact view.
install(FILES ${PROJECT_SOURCE_DIR}/viewer/index.html DESTINATION ${CMAKE_INSTALL_DATADIR}/relact/viewer)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/viewer/src DESTINATION ${CMAKE_INSTALL_DATADIR}/relact/viewer)
if(EXISTS ${PROJECT_SOURCE_DIR}/viewer/node_modules/three)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/viewer/node_modules/three/build
                    ${PROJECT_SOURCE_DIR}/viewer/node_modules/three/examples
          DESTINATION ${CMAKE_INSTALL_DATADIR}/relact/viewer/node_modules/three)
endif()
