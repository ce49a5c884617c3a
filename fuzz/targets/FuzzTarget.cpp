// A libFuzzer target: RELACT_FUZZ_TARGET names the entry of FuzzEntries.h it drives.
#include <cstdio>
#include <cstdlib>

#include "FuzzEntries.h"

namespace {
relact::internal::fuzz::Entry g_entry = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  relact::internal::fuzz::setUp(RELACT_CONFIGS_DIR);
  g_entry = relact::internal::fuzz::entryNamed(RELACT_FUZZ_TARGET);
  if (!g_entry) {
    std::fprintf(stderr, "no fuzz entry named '%s'\n", RELACT_FUZZ_TARGET);
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return g_entry(data, size);
}
