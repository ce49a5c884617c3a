# KOMO: the solver core is a static library independent of the kernel, shared by the plugin,
# its tests and bench/komo. It is linked into a plugin, so it is built like one (hidden
# visibility, no STB_GNU_UNIQUE symbols) to keep hot reload working.
add_library(komo_core STATIC
  src/BandedCholesky.cpp src/CollisionPairs.cpp src/Problem.cpp src/ProblemChecks.cpp src/Solver.cpp
  src/Specs.cpp src/StepCollisions.cpp src/TrajectoryFile.cpp)
target_include_directories(komo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(komo_core PUBLIC relact::sdk)
set_target_properties(komo_core PROPERTIES CXX_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(komo_core PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)

relact_add_activity(KOMO SOURCES src/KomoActivity.cpp LIBRARIES komo_core)

if(RELACT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
