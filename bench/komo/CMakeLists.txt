# KOMO on the 7-DOF reach around the obstacle for several T, and IPOPT on the identical problem
# when pkg-config finds it (Debian coinor-libipopt-dev).
add_executable(bench_komo bench_komo.cpp)
target_link_libraries(bench_komo PRIVATE komo_core)
target_include_directories(bench_komo PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(bench_komo PRIVATE
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo")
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
