find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

add_executable(relact main.cpp Commands.cpp CommandLine.cpp NewActivityCommand.cpp
  ScenarioOptions.cpp
  ShellCommand.cpp ShellInterpreter.cpp ShellOutput.cpp ShellPipeReader.cpp ShellReadline.cpp
  ShellScenarioWatch.cpp ShellSession.cpp ShellTimelineFilter.cpp)
target_link_libraries(relact PRIVATE relact::kernel PkgConfig::READLINE)
# `relact check` reads the bundled activities' input files with their own readers.
target_sources(relact PRIVATE ActivityInputCheck.cpp
  ${PROJECT_SOURCE_DIR}/plugins/runTrajectory/TrajectoryReader.cpp)
target_include_directories(relact PRIVATE ${PROJECT_SOURCE_DIR}/plugins/runTrajectory)
target_link_libraries(relact PRIVATE komo_core)
install(TARGETS relact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
