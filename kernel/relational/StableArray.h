#pragma once
// An append-only array whose elements never move: chunk k holds kFirst << k elements, so growth
// copies nothing (a std::vector of slots would copy every slot at each doubling and touch twice
// the memory) and an element's address stays valid while others are appended. Index i lives in
// chunk bit_width((i + kFirst) / kFirst) - 1, found with one count-leading-zeros.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>

#include "relational/HugePageAllocator.h"

namespace relact::internal {

template <class T>
class StableArray {
 public:
  StableArray() = default;
  StableArray(const StableArray&) = delete;
  StableArray& operator=(const StableArray&) = delete;
  ~StableArray() { clear(); }

  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return *address(i); }
  const T& operator[](std::size_t i) const { return *address(i); }
  T& back() { return *address(size_ - 1); }

  /// Appends a default-constructed element and returns it.
  T& emplace_back() {
    auto [chunk, offset] = locate(size_);
    if (offset == 0) chunks_[chunk] = allocator().allocate(capacityOf(chunk));
    T* element = new (chunks_[chunk] + offset) T();
    ++size_;
    return *element;
  }
  void clear() {
    for (std::size_t i = size_; i-- > 0;) address(i)->~T();
    for (std::size_t k = 0; k < kChunks && chunks_[k]; ++k) {
      allocator().deallocate(chunks_[k], capacityOf(k));
      chunks_[k] = nullptr;
    }
    size_ = 0;
  }

 private:
  static constexpr std::size_t kFirstBits = 8;
  static constexpr std::size_t kFirst = std::size_t{1} << kFirstBits;
  static constexpr std::size_t kChunks = 64 - kFirstBits;

  static HugePageAllocator<T> allocator() { return {}; }
  static std::size_t capacityOf(std::size_t chunk) { return kFirst << chunk; }
  static std::pair<std::size_t, std::size_t> locate(std::size_t i) {
    std::uint64_t j = std::uint64_t{i} + kFirst;
    std::size_t chunk = static_cast<std::size_t>(63 - __builtin_clzll(j)) - kFirstBits;
    return {chunk, static_cast<std::size_t>(j - (std::uint64_t{kFirst} << chunk))};
  }
  T* address(std::size_t i) const {
    auto [chunk, offset] = locate(i);
    return chunks_[chunk] + offset;
  }

  T* chunks_[kChunks] = {};
  std::size_t size_ = 0;
};

}  // namespace relact::internal
