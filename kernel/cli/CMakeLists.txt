add_executable(relact main.cpp Commands.cpp CommandLine.cpp ShellCommand.cpp NewActivityCommand.cpp)
target_link_libraries(relact PRIVATE relact::kernel)
install(TARGETS relact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
