#include <doctest/doctest.h>

#include <map>
#include <random>
#include <tuple>

#include "relational/BucketIndex.h"

using namespace relact::internal;

TEST_CASE("the bucket index agrees with std::map under random inserts and erases") {
  // Few distinct keys and many operations, so probe runs collide, wrap and get shifted back.
  std::mt19937 random(7);
  auto draw = [&](std::uint32_t n) { return static_cast<std::uint32_t>(random() % n); };
  BucketIndex index;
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
        const SlotBucket* bucket =
            index.find({std::get<0>(k), std::get<1>(k), std::get<2>(k)});
        REQUIRE(bucket);
        CHECK(bucket->back() == last);
      }
    }
  }
  CHECK(index.find({99, 0, 0}) == nullptr);
}
