# relact_record: MCAP recordings of runs and their replay (docs/viewer.md). Below core: it knows
# nothing of the kernel; core/KernelRecorder feeds it.
find_package(nlohmann_json 3 REQUIRED)
add_library(relact_record STATIC
  McapWriter.cpp
  McapReader.cpp
  RecordingSchemas.cpp
  RunRecorder.cpp
  RunReplay.cpp)
add_library(relact::record ALIAS relact_record)
relact_kernel_include_root(relact_record record)
target_link_libraries(relact_record
  PUBLIC relact::sdk relact_common Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
