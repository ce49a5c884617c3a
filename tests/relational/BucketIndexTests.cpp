#include <doctest/doctest.h>

#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "relational/BucketIndex.h"

using namespace relact::internal;

namespace {

/// Random inserts and erases on `index`, checked against std::map. Few distinct keys and many
/// operations, so probe runs collide, wrap and get shifted back.
void checkAgainstMap(BucketIndex& index, unsigned seed) {
  std::mt19937 random(seed);
  auto draw = [&](std::uint32_t n) { return static_cast<std::uint32_t>(random() % n); };
  std::map<std::tuple<SymbolId, SymbolId, std::uint32_t>, std::uint32_t> reference;
  for (int step = 0; step < 20000; ++step) {
    BucketKey key{draw(5), draw(40), draw(3)};
    auto ref = std::make_tuple(key.predicate, key.symbol, key.arityAndPosition);
    if (draw(3) == 0) {
      index.erase(key);
      reference.erase(ref);
    } else {
      auto [bucket, isNew] = index.tryEmplace(key);
      CHECK(isNew == (reference.count(ref) == 0));
      bucket->push_back(static_cast<std::uint32_t>(step));
      reference[ref] = static_cast<std::uint32_t>(step);
    }
    if (step % 1000 == 0 || step == 19999) {
      REQUIRE(index.size() == reference.size());
      for (const auto& [k, last] : reference) {
        const SlotBucket* bucket = index.find({std::get<0>(k), std::get<1>(k), std::get<2>(k)});
        REQUIRE(bucket);
        CHECK(bucket->back() == last);
      }
    }
  }
  CHECK(index.find({99, 0, 0}) == nullptr);
}

}  // namespace

TEST_CASE("the bucket index agrees with std::map under random inserts and erases") {
  BucketIndex index;
  checkAgainstMap(index, 7);
}

TEST_CASE("a bucket index reserved to a capacity that is no power of two stays correct") {
  // A fact file reserves 5/4 of its keys; probe runs then wrap at an odd capacity.
  BucketIndex index;
  index.reserve(400);
  CHECK(index.capacity() == 501);
  checkAgainstMap(index, 13);
  BucketIndex small;
  small.reserve(37);
  CHECK(small.capacity() == 47);
  checkAgainstMap(small, 17);  // grows past its reserve, by half each time
  CHECK(small.capacity() > 47);
  CHECK(small.capacity() * 4 >= small.size() * 5);
}

TEST_CASE("a slot bucket agrees with std::vector across its inline and heap forms") {
  // Sizes wander between 0 and ~300, so the bucket moves inline <-> heap and grows and shrinks.
  std::mt19937 random(11);
  SlotBucket bucket;
  std::vector<std::uint32_t> reference;
  for (std::uint32_t step = 0; step < 50000; ++step) {
    bool grow = reference.empty() || random() % 100 < (step / 5000 % 2 ? 35u : 65u);
    if (grow) {
      bucket.push_back(step);
      reference.push_back(step);
    } else {
      std::uint32_t i = static_cast<std::uint32_t>(random() % reference.size());
      bucket[i] = bucket.back();  // the swap-and-pop the state's unlink does
      reference[i] = reference.back();
      bucket.pop_back();
      reference.pop_back();
    }
    REQUIRE(bucket.size() == reference.size());
    if (step % 97 == 0)
      CHECK(std::vector<std::uint32_t>(bucket.begin(), bucket.end()) == reference);
  }
  SlotBucket moved = std::move(bucket);
  CHECK(bucket.empty());
  CHECK(std::vector<std::uint32_t>(moved.begin(), moved.end()) == reference);
}
