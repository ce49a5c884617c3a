#pragma once
// The slots of one argument-index bucket. Most buckets of a large fact file hold one or two slots
// (a symbol that occurs in one fact), so those live inline in the 12-byte bucket itself: no heap
// block per bucket, nothing to free at tear-down. From three slots on they move to a heap block
// that starts with its capacity; it shrinks only when a quarter full and goes back inline at one
// slot, so a bucket that oscillates around a boundary does not allocate on every change.
#include <cstdint>
#include <cstring>
#include <utility>

#include "relational/HugePageAllocator.h"

namespace relact::internal {

class SlotBucket {
 public:
  SlotBucket() = default;
  SlotBucket(const SlotBucket&) = delete;
  SlotBucket& operator=(const SlotBucket&) = delete;
  SlotBucket(SlotBucket&& other) noexcept { steal(other); }
  SlotBucket& operator=(SlotBucket&& other) noexcept {
    if (this != &other) {
      release();
      steal(other);
    }
    return *this;
  }
  ~SlotBucket() { release(); }

  std::uint32_t size() const { return sizeAndMode_ & kSizeMask; }
  bool empty() const { return size() == 0; }
  const std::uint32_t* begin() const { return data(); }
  const std::uint32_t* end() const { return data() + size(); }
  std::uint32_t& operator[](std::uint32_t i) { return data()[i]; }
  std::uint32_t operator[](std::uint32_t i) const { return data()[i]; }
  std::uint32_t back() const { return data()[size() - 1]; }

  void push_back(std::uint32_t slot) {
    std::uint32_t n = size();
    if (!onHeap()) {
      if (n < kInline) {
        words_[n] = slot;
        ++sizeAndMode_;
        return;
      }
      moveToHeap(2 * kInline);
    } else if (n == capacity()) {
      reallocate(2 * n);
    }
    data()[n] = slot;
    ++sizeAndMode_;
  }
  void pop_back() {
    --sizeAndMode_;
    if (!onHeap()) return;
    std::uint32_t n = size();
    if (n < kInline) {
      std::uint32_t* block = heap();
      std::uint32_t kept[kInline];
      std::memcpy(kept, block + 1, n * sizeof(std::uint32_t));
      freeBlock(block);
      std::memcpy(words_, kept, sizeof kept);
      sizeAndMode_ = n;
    } else if (4 * n <= capacity() && capacity() > 4 * kInline) {
      reallocate(capacity() / 2);
    }
  }

 private:
  static constexpr std::uint32_t kInline = 2;
  static constexpr std::uint32_t kHeapBit = 0x80000000u;
  static constexpr std::uint32_t kSizeMask = ~kHeapBit;
  using Allocator = HugePageAllocator<std::uint32_t>;

  bool onHeap() const { return (sizeAndMode_ & kHeapBit) != 0; }
  // The block pointer is kept in the two inline words, so that a bucket is 12 bytes with
  // 4-byte alignment and an index entry (key and bucket) 24.
  std::uint32_t* heap() const {
    std::uint32_t* block;
    std::memcpy(&block, words_, sizeof block);
    return block;
  }
  void setHeap(std::uint32_t* block) { std::memcpy(words_, &block, sizeof block); }
  std::uint32_t capacity() const { return heap()[0]; }
  std::uint32_t* data() { return onHeap() ? heap() + 1 : words_; }
  const std::uint32_t* data() const { return onHeap() ? heap() + 1 : words_; }

  static std::uint32_t* allocateBlock(std::uint32_t capacity) {
    std::uint32_t* block = Allocator().allocate(std::size_t{capacity} + 1);
    block[0] = capacity;
    return block;
  }
  static void freeBlock(std::uint32_t* block) {
    Allocator().deallocate(block, std::size_t{block[0]} + 1);
  }
  void moveToHeap(std::uint32_t capacity) {
    std::uint32_t* block = allocateBlock(capacity);
    std::memcpy(block + 1, words_, size() * sizeof(std::uint32_t));
    setHeap(block);
    sizeAndMode_ |= kHeapBit;
  }
  void reallocate(std::uint32_t capacity) {
    std::uint32_t* old = heap();
    std::uint32_t* block = allocateBlock(capacity);
    std::memcpy(block + 1, old + 1, size() * sizeof(std::uint32_t));
    freeBlock(old);
    setHeap(block);
  }
  void release() {
    if (onHeap()) freeBlock(heap());
    sizeAndMode_ = 0;
  }
  void steal(SlotBucket& other) {
    sizeAndMode_ = other.sizeAndMode_;
    std::memcpy(words_, other.words_, sizeof words_);
    other.sizeAndMode_ = 0;
  }

  std::uint32_t sizeAndMode_ = 0;  // the size; the high bit set: the slots are on the heap
  std::uint32_t words_[kInline] = {};
};

}  // namespace relact::internal
