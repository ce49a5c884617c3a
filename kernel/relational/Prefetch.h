#pragma once
// A cache prefetch hint for the fact store's hash tables: a bulk load or a batch of rule firings
// knows its next lookups some steps ahead, so their cache misses can overlap.

namespace relact::internal {

/// Starts loading the cache line of `address`; a hint only.
inline void prefetchLine(const void* address) {
#if defined(__x86_64__)
  // GCC 12 drops a __builtin_prefetch whose result it cannot see used.
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(address)));
#else
  __builtin_prefetch(address);
#endif
}

}  // namespace relact::internal
