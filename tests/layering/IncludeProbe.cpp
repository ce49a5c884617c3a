// Compiled only by layering.roots (tests/layering/CMakeLists.txt): PROBE_HEADER is a header of
// another kernel part, which must be found only by targets that link that part.
#include PROBE_HEADER

int layeringProbe() {
  return 0;
}
