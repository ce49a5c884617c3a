# The Python module `relact` (docs/scripting.md): a package in <build>/lib/python/relact/ with
# the compiled kernel binding _relact, for the python3 on PATH (pyenv's here, not /usr/bin's).
option(RELACT_BUILD_PYTHON "Build the Python module relact" ON)
if(NOT RELACT_BUILD_PYTHON)
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE)
  find_program(RELACT_PATH_PYTHON3 python3 NO_CACHE REQUIRED)
  # A pyenv shim is a script: ask it for the interpreter it runs.
  execute_process(COMMAND ${RELACT_PATH_PYTHON3} -c "import sys; print(sys.executable)"
                  OUTPUT_VARIABLE RELACT_PYTHON3 OUTPUT_STRIP_TRAILING_WHITESPACE
                  COMMAND_ERROR_IS_FATAL ANY)
  set(Python3_EXECUTABLE "${RELACT_PYTHON3}" CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(RELACT_PYTHON_DIR "${CMAKE_BINARY_DIR}/lib/python")
# NO_EXTRAS: no LTO (the kernel library is built without it) and no stripping.
pybind11_add_module(relact_python MODULE NO_EXTRAS src/module.cpp src/ScriptSession.cpp)
target_link_libraries(relact_python PRIVATE relact::kernel)
set_target_properties(relact_python PROPERTIES
  OUTPUT_NAME _relact
  LIBRARY_OUTPUT_DIRECTORY "${RELACT_PYTHON_DIR}/relact")

# The pure-Python part of the package, copied next to the binding whenever it changes.
set(relact_python_sources relact/__init__.py relact/_interrupts.py)
set(relact_python_copies)
foreach(file ${relact_python_sources})
  add_custom_command(OUTPUT "${RELACT_PYTHON_DIR}/${file}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/${file}"
            "${RELACT_PYTHON_DIR}/${file}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
  list(APPEND relact_python_copies "${RELACT_PYTHON_DIR}/${file}")
endforeach()
add_custom_target(relact_python_package ALL DEPENDS ${relact_python_copies})
add_dependencies(relact_python relact_python_package)

if(RELACT_BUILD_TESTS)
  # The Python suites (tests/python): each prints "N tests, N passed, N failed" at its end.
  set(python_test_env
    "PYTHONPATH=${RELACT_PYTHON_DIR}"
    "RELACT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")
  foreach(suite session strategies interrupt docs share)
    add_test(NAME python.${suite}
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT "${python_test_env}")
  endforeach()
  # Under a sanitizer the interpreter (not instrumented) must load the sanitizer's runtime before
  # the binding. CPython does not free everything at exit, so LeakSanitizer stays off here (the
  # C++ suites check the kernel for leaks); address and UB errors still fail the suites.
  if(RELACT_ASAN OR RELACT_TSAN)
    if(RELACT_ASAN)
      set(sanitizer_runtime libasan.so)
    else()
      set(sanitizer_runtime libtsan.so)
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${sanitizer_runtime}
                    OUTPUT_VARIABLE sanitizer_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    # ASan finds the C++ runtime's __cxa_throw at start only if it is loaded then, too.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                    OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(sanitizer_runtime "${sanitizer_runtime}:${cxx_runtime}")
    foreach(suite session strategies interrupt docs share)
      set_property(TEST python.${suite} APPEND PROPERTY ENVIRONMENT "LD_PRELOAD=${sanitizer_runtime}")
      set_property(TEST python.${suite} PROPERTY ENVIRONMENT_MODIFICATION
                   "ASAN_OPTIONS=string_append::detect_leaks=0")
    endforeach()
  endif()
endif()

# Installed as in the build tree: lib/python/relact/ next to lib/relact/plugins/.
install(TARGETS relact_python LIBRARY DESTINATION lib/python/relact)
install(FILES ${relact_python_sources} DESTINATION lib/python/relact)
