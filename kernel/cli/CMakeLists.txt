find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

add_executable(relact main.cpp Commands.cpp CommandLine.cpp NewActivityCommand.cpp PlanCommand.cpp
  ScenarioOptions.cpp
  ShellCommand.cpp ShellInterpreter.cpp ShellOutput.cpp ShellPipeReader.cpp ShellReadline.cpp
  ShellScenarioWatch.cpp ShellSession.cpp ShellTimelineFilter.cpp)
target_link_libraries(relact PRIVATE relact::kernel relact::planning PkgConfig::READLINE)
install(TARGETS relact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
