# Fuzzing (docs in fuzz/RESULTS.md and docs/scenario.md): the entry points, shared by the
# libFuzzer targets (RELACT_FUZZ, clang) and the corpus replay test of every build.
add_library(relact_fuzz_entries STATIC FuzzEntries.cpp
  ${PROJECT_SOURCE_DIR}/plugins/runTrajectory/TrajectoryReader.cpp)
target_include_directories(relact_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/plugins/runTrajectory)
target_link_libraries(relact_fuzz_entries PUBLIC relact::kernel komo_core)

# One target per input kind; each has a seed corpus in corpus/<target>/.
set(RELACT_FUZZ_TARGETS fact_text rules_yaml rules_original scenario urdf komo_specs trajectory
  planning_domain)
set(RELACT_FUZZ_TARGETS ${RELACT_FUZZ_TARGETS} PARENT_SCOPE)
set(RELACT_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus PARENT_SCOPE)

if(RELACT_FUZZ)
  add_custom_target(fuzz_all)
  foreach(target ${RELACT_FUZZ_TARGETS})
    add_executable(fuzz_${target} targets/FuzzTarget.cpp)
    target_link_libraries(fuzz_${target} PRIVATE relact_fuzz_entries)
    target_compile_definitions(fuzz_${target} PRIVATE RELACT_FUZZ_TARGET="${target}"
      RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all fuzz_${target})
    # The smoke run of the test suite: a fixed seed, 20000 inputs (2000 where every input
    # builds a Simbody world: about 60 a second), new ones into a scratch folder so that the
    # saved corpus only grows by hand (fuzz/run.sh).
    set(runs 20000)
    if(target STREQUAL "scenario" OR target STREQUAL "urdf")
      set(runs 2000)
    endif()
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/smoke/${target})
    add_test(NAME fuzz.smoke.${target}
      COMMAND ${CMAKE_COMMAND} -E env UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
        LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp
        sh -c "rm -rf '${scratch}' && mkdir -p '${scratch}' && exec \"$0\" -seed=1 -runs=${runs} -timeout=20 -rss_limit_mb=2048 -artifact_prefix='${scratch}/' '${scratch}' '${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}'"
        $<TARGET_FILE:fuzz_${target}>)
    set_tests_properties(fuzz.smoke.${target} PROPERTIES LABELS fuzz)
  endforeach()
endif()
