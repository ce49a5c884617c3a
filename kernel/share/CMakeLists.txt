# The Cyclone DDS bridge (docs/sharing.md): kernels publish and subscribe facts. Cyclone stays here.
find_package(CycloneDDS REQUIRED)
add_library(relact_share STATIC FactBridge.cpp FactFilter.cpp FactSample.cpp CycloneDomain.cpp)
add_library(relact::share ALIAS relact_share)
target_include_directories(relact_share PUBLIC ${PROJECT_SOURCE_DIR}/kernel)
target_link_libraries(relact_share PUBLIC relact::relational relact_common PRIVATE CycloneDDS::ddsc)
