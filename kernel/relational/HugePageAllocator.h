#pragma once
// A std::allocator replacement for the fact store's large arrays. Blocks of 1 MiB and more are
// rounded up to whole 2 MiB pages, aligned to 2 MiB and advised as transparent huge pages
// (madvise MADV_HUGEPAGE), so that the
// first touch of a big slot or index array costs one page fault per 2 MiB instead of one per
// 4 KiB; on a virtual machine a 4 KiB fault costs microseconds. Smaller blocks come from the
// ordinary operator new. The advice is only advice: without THP the memory is ordinary.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>

namespace relact::internal {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// Advises [data, data + bytes) (both 2 MiB aligned) as huge pages; failures are ignored.
inline void adviseHugePages(void* data, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
  madvise(data, bytes, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// Advises the whole 2 MiB pages inside [data, data + bytes) of a block that is not touched yet
/// (one from another allocator, say a reserved std::vector) as huge pages.
inline void adviseHugePagesWithin(void* data, std::size_t bytes) noexcept {
  auto begin = reinterpret_cast<std::uintptr_t>(data);
  std::uintptr_t first = (begin + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  std::uintptr_t last = (begin + bytes) / kHugePageBytes * kHugePageBytes;
  if (last > first) adviseHugePages(reinterpret_cast<void*>(first), last - first);
}

inline std::size_t roundedUp(std::size_t bytes) {
  return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

template <class T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes / 2) return static_cast<T*>(::operator new(bytes));
    // From 1 MiB on, whole huge pages: at most half of the last one stays unused.
    void* data = ::operator new(roundedUp(bytes), std::align_val_t{kHugePageBytes});
    adviseHugePages(data, roundedUp(bytes));
    return static_cast<T*>(data);
  }
  void deallocate(T* data, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageBytes / 2)
      ::operator delete(data);
    else
      ::operator delete(data, std::align_val_t{kHugePageBytes});
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept {
    return false;
  }
};

}  // namespace relact::internal
