add_library(relact_kernel STATIC
  ActivityHost.cpp
  EventLog.cpp
  Kernel.cpp
  Logger.cpp
  PluginLibrary.cpp
  PluginLoader.cpp
  PluginReloader.cpp
  KernelReload.cpp
  KernelRecorder.cpp
  Scenario.cpp
  SharedState.cpp
  YamlReader.cpp)
add_library(relact::kernel ALIAS relact_kernel)
target_include_directories(relact_kernel PUBLIC ${PROJECT_SOURCE_DIR}/kernel)
target_link_libraries(relact_kernel PUBLIC
  relact::sdk relact_common relact::relational relact::world relact::record yaml-cpp
  Boost::filesystem Threads::Threads ${CMAKE_DL_LIBS})
