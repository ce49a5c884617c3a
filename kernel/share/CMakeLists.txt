# The Cyclone DDS bridge (docs/sharing.md): kernels publish and subscribe facts. Cyclone stays here.
find_package(CycloneDDS REQUIRED)
add_library(relact_share STATIC FactBridge.cpp FactFilter.cpp FactSample.cpp CycloneDomain.cpp)
add_library(relact::share ALIAS relact_share)
relact_kernel_include_root(relact_share share)
target_link_libraries(relact_share PUBLIC relact::relational relact_common PRIVATE CycloneDDS::ddsc)
