add_library(relact_kernel STATIC
  ActivityHost.cpp
  ActivityTable.cpp
  EventLog.cpp
  FactSharing.cpp
  InterruptRequests.cpp
  Kernel.cpp
  Logger.cpp
  PluginLibrary.cpp
  PlannerActivity.cpp
  RealtimeReport.cpp
  RealtimeScheduling.cpp
  PluginLoader.cpp
  PluginReloader.cpp
  ReloadCoordinator.cpp
  RunMonitor.cpp
  KernelCheck.cpp
  KernelIsolation.cpp
  KernelRealtime.cpp
  KernelRecorder.cpp
  Scenario.cpp
  ScenarioFacts.cpp
  ScenarioWarnings.cpp
  ScriptedEvents.cpp
  ShareSection.cpp
  SharedState.cpp
  StepWatchdog.cpp
  TickClock.cpp
  TickStatistics.cpp)
add_library(relact::kernel ALIAS relact_kernel)
relact_kernel_include_root(relact_kernel core)
target_link_libraries(relact_kernel PUBLIC
  relact::sdk relact_common relact::relational relact::planning relact::world relact::share
  relact_isolation relact::record yaml-cpp
  Boost::filesystem Threads::Threads ${CMAKE_DL_LIBS})
