#include "relational/ChangedFact.h"

#include <utility>

namespace relact::internal {

std::uint32_t ChangeBatch::add(const SymbolId* tuple, std::uint32_t arity) {
  if (starts.empty()) starts.push_back(0);
  ids.insert(ids.end(), tuple, tuple + arity);
  starts.push_back(static_cast<std::uint32_t>(ids.size()));
  return static_cast<std::uint32_t>(starts.size() - 2);
}

ChangedFact::ChangedFact(Fact fact) : fact_(new Fact(std::move(fact))) {}

ChangedFact::ChangedFact(const ChangedFact& other) : batch_(other.batch_), index_(other.index_) {
  // A fact that lives only here must be copied; one from a batch can be rebuilt.
  if (!batch_) fact_.store(new Fact(other.get()), std::memory_order_relaxed);
}

ChangedFact::ChangedFact(ChangedFact&& other) noexcept
    : batch_(std::move(other.batch_)), index_(other.index_) {
  fact_.store(other.fact_.exchange(nullptr, std::memory_order_relaxed), std::memory_order_relaxed);
}

ChangedFact& ChangedFact::operator=(ChangedFact other) noexcept {
  std::swap(batch_, other.batch_);
  std::swap(index_, other.index_);
  Fact* mine = fact_.load(std::memory_order_relaxed);
  fact_.store(other.fact_.load(std::memory_order_relaxed), std::memory_order_relaxed);
  other.fact_.store(mine, std::memory_order_relaxed);
  return *this;
}

ChangedFact::~ChangedFact() {
  delete fact_.load(std::memory_order_relaxed);
}

std::string ChangedFact::text() const {
  if (!batch_ || fact_.load(std::memory_order_acquire)) return toString(get());
  std::uint32_t begin = batch_->starts[index_], end = batch_->starts[index_ + 1];
  std::string out = "(";
  for (std::uint32_t i = begin; i < end; ++i) {
    if (i > begin) out += ' ';
    out += batch_->symbols->name(batch_->ids[i]);
  }
  return out + ")";
}

const std::string& ChangedFact::predicate() const {
  static const std::string kEmpty;
  if (!batch_ || fact_.load(std::memory_order_acquire)) {
    const Fact& f = get();
    return f.symbols.empty() ? kEmpty : f.symbols.front();
  }
  std::uint32_t begin = batch_->starts[index_], end = batch_->starts[index_ + 1];
  return begin == end ? kEmpty : batch_->symbols->name(batch_->ids[begin]);
}

const Fact& ChangedFact::get() const {
  if (const Fact* built = fact_.load(std::memory_order_acquire)) return *built;
  if (!batch_) {  // moved from
    static const Fact kNone;
    return kNone;
  }
  auto fact = std::make_unique<Fact>();
  std::uint32_t begin = batch_->starts[index_], end = batch_->starts[index_ + 1];
  fact->symbols.reserve(end - begin);
  for (std::uint32_t i = begin; i < end; ++i)
    fact->symbols.push_back(batch_->symbols->name(batch_->ids[i]));
  Fact* expected = nullptr;
  if (fact_.compare_exchange_strong(expected, fact.get(), std::memory_order_acq_rel,
                                    std::memory_order_acquire))
    return *fact.release();
  return *expected;  // another reader was first
}

}  // namespace relact::internal
