# KOMO on the shipped scenes (the kernel builds them from their YAML, through the SDK's test
# harness) for several T, and IPOPT on the identical problem when pkg-config finds it (Debian
# coinor-libipopt-dev).
if(NOT TARGET relact::testing)
  message(STATUS "bench/komo: no relact::testing (doctest missing), not built")
  return()
endif()
add_executable(bench_komo bench_komo.cpp)
target_link_libraries(bench_komo PRIVATE komo_core relact::testing yaml-cpp)
target_compile_definitions(bench_komo PRIVATE
  RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
  RELACT_THIRD_PARTY_ROBOTS="${RELACT_THIRD_PARTY_ROBOTS}")
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(IPOPT_FOUND)
  target_sources(bench_komo PRIVATE IpoptReach.cpp)
  target_link_libraries(bench_komo PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(bench_komo PRIVATE KOMO_BENCH_IPOPT=1)
  message(STATUS "bench/komo: IPOPT ${IPOPT_VERSION} found, comparison enabled")
else()
  message(STATUS "bench/komo: IPOPT not found, KOMO only")
endif()
