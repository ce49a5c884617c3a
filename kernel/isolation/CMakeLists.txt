# The worker-process host (docs/isolation.md): the kernel's side (WorkerPlacement, WorkerProcess,
# RemoteInstance), the shared-memory channel, and relact-worker, the child that hosts a plugin.
add_library(relact_isolation STATIC
  CommandWaiter.cpp
  ExitGuard.cpp
  FatalSignalGuard.cpp
  RemoteInstance.cpp
  SharedChannel.cpp
  WireFormat.cpp
  WorkerPlacement.cpp
  WorkerProcess.cpp
  WorkerRuntime.cpp)
relact_kernel_include_root(relact_isolation isolation)
target_link_libraries(relact_isolation PUBLIC relact::sdk relact_common Threads::Threads
  ${CMAKE_DL_LIBS} rt)

add_executable(relact-worker WorkerMain.cpp)
target_link_libraries(relact-worker PRIVATE relact_kernel relact_isolation)
install(TARGETS relact-worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
