add_library(relact_kernel STATIC
  ActivityHost.cpp
  EventLog.cpp
  Kernel.cpp
  Logger.cpp
  PluginLibrary.cpp
  PlannerActivity.cpp
  PluginLoader.cpp
  PluginReloader.cpp
  KernelReload.cpp
  KernelCheck.cpp
  KernelIsolation.cpp
  KernelRecorder.cpp
  KernelShare.cpp
  Scenario.cpp
  ScenarioWarnings.cpp
  ShareSection.cpp
  SharedState.cpp
  StepWatchdog.cpp)
add_library(relact::kernel ALIAS relact_kernel)
target_include_directories(relact_kernel PUBLIC ${PROJECT_SOURCE_DIR}/kernel)
target_link_libraries(relact_kernel PUBLIC
  relact::sdk relact_common relact::relational relact::planning relact::world relact::share
  relact_isolation relact::record yaml-cpp
  Boost::filesystem Threads::Threads ${CMAKE_DL_LIBS})
