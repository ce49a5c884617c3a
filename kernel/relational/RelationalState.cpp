#include "relational/RelationalState.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace relact::internal {

namespace {

std::atomic<std::uint64_t> nextIdentity{1};

constexpr std::uint32_t kMaxArity = 0xffff;
// PendingChange::snapshot of an Add whose tuple was copied to removedIds_ (at `slot`) before the
// fact changed or went.
constexpr std::uint32_t kIdsCopied = 0xfffffffeu;

}  // namespace

RelationalState::RelationalState()
    : symbols_(std::make_shared<SymbolTable>()),
      tuples_(SlotTuple{&slots_}),
      identity_(nextIdentity++) {}

const RelationalState::Bucket* RelationalState::bucket(SymbolId predicate, std::uint32_t arity,
                                                       std::uint32_t position,
                                                       SymbolId symbol) const {
  return buckets_.find({predicate, symbol, arity << 16 | position});
}

const std::vector<SymbolId>* RelationalState::predicatesWithArity(std::uint32_t arity) const {
  auto it = predicatesByArity_.find(arity);
  return it == predicatesByArity_.end() ? nullptr : &it->second;
}

bool RelationalState::lookupIds(const std::vector<std::string>& tuple,
                                std::vector<SymbolId>& ids) const {
  ids.clear();
  for (const std::string& symbol : tuple) {
    SymbolId id = symbols_->find(symbol);
    if (id == kNoSymbol) return false;
    ids.push_back(id);
  }
  return !ids.empty();
}

RelationalState::~RelationalState() {
  for (std::size_t slot = 0; slot < slots_.size(); ++slot) {
    delete slots_[slot].fact.load(std::memory_order_relaxed);
    if (slots_[slot].arity > kInlineArity) delete[] slots_[slot].heapData();
  }
}

bool RelationalState::add(const Fact& fact) {
  if (fact.symbols.empty())
    throw std::invalid_argument("RelationalState::add: a fact needs a symbol");
  if (fact.symbols.size() > kMaxArity)
    throw std::invalid_argument("RelationalState::add: fact has too many symbols");
  for (const std::string& symbol : fact.symbols)
    if (!isSymbol(symbol))
      throw std::invalid_argument("RelationalState::add: '" + symbol + "' in fact " +
                                  fact.tupleString() + " is not a valid symbol");
  std::vector<SymbolId> ids;
  ids.reserve(fact.symbols.size());
  for (const std::string& symbol : fact.symbols) ids.push_back(symbols_->intern(symbol));
  return insert({ids.data(), static_cast<std::uint32_t>(ids.size())}, relact::Params(fact.params),
                fact.value);
}

bool RelationalState::addTuple(IdSpan tuple, relact::Params params, std::optional<double> value) {
  return insert(tuple, std::move(params), value);
}

Fact RelationalState::buildFact(SlotId slot) const {
  const Slot& s = slots_[slot];
  if (const Fact* built = s.fact.load(std::memory_order_acquire)) return *built;
  Fact fact;
  fact.symbols.reserve(s.arity);
  for (std::uint32_t i = 0; i < s.arity; ++i) fact.symbols.push_back(symbols_->name(s.data()[i]));
  return fact;
}

const Fact& RelationalState::factOf(SlotId slot) const {
  const Slot& s = slots_[slot];
  if (const Fact* built = s.fact.load(std::memory_order_acquire)) return *built;
  auto fact = std::make_unique<Fact>(buildFact(slot));
  Fact* expected = nullptr;
  if (s.fact.compare_exchange_strong(expected, fact.get(), std::memory_order_acq_rel,
                                     std::memory_order_acquire))
    return *fact.release();
  return *expected;  // another reader was first
}

namespace {

/// Whether a fact that has `params` and `value` (none: no Fact built, so neither) has these.
bool sameExtras(const Fact* fact, const relact::Params& params, std::optional<double> value) {
  if (!fact) return params.empty() && !value;
  // A NaN value equals NaN, as in operator==(Fact, Fact).
  bool sameValue = fact->value.has_value() == value.has_value() &&
                   (!value || *fact->value == *value ||
                    (std::isnan(*fact->value) && std::isnan(*value)));
  return sameValue && fact->params == params;
}

/// A tuple's term in the set hash: the table's hash mixed once more (splitmix64's finaliser), so
/// that a sum of terms does not cancel structure the table hash keeps.
std::uint64_t tupleSetTerm(IdSpan tuple) {
  std::uint64_t h = hashTuple(tuple) + 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

}  // namespace

bool RelationalState::insert(IdSpan tuple, relact::Params&& params, std::optional<double> value) {
  if (SlotId present = tuples_.find(tuple); present != kNoSlot) {
    Fact* old = slots_[present].fact.load(std::memory_order_relaxed);
    if (sameExtras(old, params, value)) return false;
    // Same tuple, new parameters or value: an update. Matching looks at tuples only, so the
    // rule engine's journal does not see it (it is no new activation, docs/facts-and-rules.md
    // refraction).
    snapshotPending(present);
    Fact& fact = old ? *old : const_cast<Fact&>(factOf(present));
    fact.params = std::move(params);
    fact.value = value;
    recordAdd(present);
    return true;
  }
  SlotId slot = allocateSlot(tuple);
  Slot& s = slots_[slot];
  if (!params.empty() || value) {
    auto fact = std::make_unique<Fact>(buildFact(slot));
    fact->params = std::move(params);
    fact->value = value;
    s.fact.store(fact.release(), std::memory_order_release);
  }
  link(slot);
  tuples_.insert(slot);
  tupleSetHash_ += tupleSetTerm(tuple);
  if (journaling_) journal_.entries.push_back({ChangeOp::Add, slot, s.arity, s.seq});
  recordAdd(slot);
  return true;
}

void RelationalState::reserveFacts(std::size_t facts) {
  tuples_.reserve(facts);
  // A power of two, as growing would reach: the rules that run after a load then append to
  // the list without copying it at once (untouched capacity costs no memory), and many small
  // files do not reallocate for each.
  std::size_t capacity = 16;
  while (capacity < changes_.size() + facts) capacity *= 2;
  if (changes_.capacity() < capacity) changes_.reserve(capacity);
}

RelationalState::SlotId RelationalState::allocateSlot(IdSpan tuple) {
  SlotId slot;
  if (!freeSlots_.empty()) {
    slot = freeSlots_.back();
    freeSlots_.pop_back();
  } else {
    if (slots_.size() >= kNoSlot) throw std::length_error("RelationalState: too many facts");
    slot = static_cast<SlotId>(slots_.size());
    slots_.emplace_back();
  }
  Slot& s = slots_[slot];
  s.arity = tuple.size;
  if (tuple.size > kInlineArity) {
    SymbolId* block = new SymbolId[2 * tuple.size];
    std::memcpy(s.inlineData, &block, sizeof block);
  }
  std::copy(tuple.begin(), tuple.end(), s.data());
  s.seq = nextSeq_++;
  return slot;
}

void RelationalState::releaseSlot(SlotId slot) {
  Slot& s = slots_[slot];
  delete s.fact.exchange(nullptr, std::memory_order_relaxed);
  if (s.arity > kInlineArity) delete[] s.heapData();
  s.seq = 0;
  s.arity = 0;
  freeSlots_.push_back(slot);
}

void RelationalState::link(SlotId slot) {
  Slot& s = slots_[slot];
  IdSpan tuple{s.data(), s.arity};
  for (std::uint32_t position = 0; position < s.arity; ++position) {
    auto [bucket, isNew] = buckets_.tryEmplace(keyOf(tuple, position));
    s.data()[s.arity + position] = static_cast<SymbolId>(bucket->size());
    bucket->push_back(slot);
    if (isNew && position == 0) {
      auto& predicates = predicatesByArity_[s.arity];
      if (std::find(predicates.begin(), predicates.end(), tuple.data[0]) == predicates.end())
        predicates.push_back(tuple.data[0]);
    }
  }
}

void RelationalState::unlink(SlotId slot) {
  Slot& s = slots_[slot];
  IdSpan tuple{s.data(), s.arity};
  for (std::uint32_t position = 0; position < s.arity; ++position) {
    BucketKey key = keyOf(tuple, position);
    Bucket& b = *buckets_.find(key);
    SymbolId index = s.data()[s.arity + position];
    SlotId moved = b.back();
    b[index] = moved;
    slots_[moved].data()[slots_[moved].arity + position] = index;
    b.pop_back();
    if (b.empty()) buckets_.erase(key);
  }
}

bool RelationalState::removeTuple(IdSpan tuple) {
  SlotId slot = tuples_.find(tuple);
  if (slot == kNoSlot) return false;
  Slot& s = slots_[slot];
  if (journaling_) {
    journal_.entries.push_back(
        {ChangeOp::Remove, static_cast<std::uint32_t>(journal_.ids.size()), s.arity, s.seq});
    journal_.ids.insert(journal_.ids.end(), tuple.begin(), tuple.end());
  }
  tupleSetHash_ -= tupleSetTerm(tupleOf(slot));
  tuples_.erase(tupleOf(slot));
  unlink(slot);
  snapshotPending(slot);
  if (hasExtras(slot)) {
    changes_.push_back({ChangeOp::Remove, 0, 0, static_cast<std::uint32_t>(snapshots_.size())});
    snapshots_.push_back(buildFact(slot));
  } else {
    changes_.push_back(
        {ChangeOp::Remove, static_cast<std::uint32_t>(removedIds_.size()), s.arity, kNone});
    removedIds_.insert(removedIds_.end(), tuple.begin(), tuple.end());
    pendingIds_ += tuple.size;
  }
  releaseSlot(slot);
  return true;
}

bool RelationalState::remove(const std::vector<std::string>& tuple) {
  std::vector<SymbolId> ids;
  if (!lookupIds(tuple, ids)) return false;
  return removeTuple({ids.data(), static_cast<std::uint32_t>(ids.size())});
}

bool RelationalState::apply(const Fact& fact) {
  return fact.negated ? remove(fact.symbols) : add(fact);
}

void RelationalState::recordAdd(SlotId slot) {
  slots_[slot].pendingAdd = static_cast<std::uint32_t>(changes_.size());
  pendingIds_ += slots_[slot].arity;
  changes_.push_back({ChangeOp::Add, slot, 0, kNone});
}

void RelationalState::snapshotPending(SlotId slot) {
  Slot& s = slots_[slot];
  if (s.pendingAdd == kNone) return;
  PendingChange& change = changes_[s.pendingAdd];
  if (hasExtras(slot)) {
    change.snapshot = static_cast<std::uint32_t>(snapshots_.size());
    snapshots_.push_back(buildFact(slot));
  } else {
    // A plain tuple is all the event needs: its ids, not a Fact with its strings (a token
    // walked along a chain is added and removed again in each of 10^5 firings of one run).
    change.slot = static_cast<std::uint32_t>(removedIds_.size());
    change.arity = s.arity;
    change.snapshot = kIdsCopied;
    removedIds_.insert(removedIds_.end(), s.data(), s.data() + s.arity);
  }
  s.pendingAdd = kNone;
}

bool RelationalState::contains(const std::vector<std::string>& tuple) const {
  return find(tuple) != nullptr;
}

const Fact* RelationalState::find(const std::vector<std::string>& tuple) const {
  std::vector<SymbolId> ids;
  if (!lookupIds(tuple, ids)) return nullptr;
  SlotId slot = tuples_.find({ids.data(), static_cast<std::uint32_t>(ids.size())});
  return slot == kNoSlot ? nullptr : &factOf(slot);
}

std::vector<const Fact*> RelationalState::query(const std::vector<std::string>& pattern) const {
  Fact tuple;
  tuple.symbols = pattern;
  return query(FactPattern(tuple));
}

std::vector<const Fact*> RelationalState::query(const FactPattern& pattern) const {
  std::vector<const Fact*> found;
  auto arity = static_cast<std::uint32_t>(pattern.arity());
  if (arity == 0 || arity > kMaxArity) return found;
  std::vector<SymbolId> ids(arity, kNoSymbol);
  for (std::uint32_t i = 0; i < arity; ++i) {
    const FactPattern::Term& term = pattern.terms()[i];
    if (term.variable != FactPattern::Term::kConstant) continue;
    ids[i] = symbols_->find(term.symbol);
    if (ids[i] == kNoSymbol) return found;
  }
  forEachCandidate(ids.data(), arity, [&](SlotId slot) {
    const SymbolId* tuple = slots_[slot].data();
    for (std::uint32_t i = 0; i < arity; ++i)
      if (tuple[i] != tuple[pattern.firstPlaceOf(i)]) return true;
    const Fact& fact = factOf(slot);
    if (!pattern.hasExtras() || pattern.matches(fact)) found.push_back(&fact);
    return true;
  });
  return found;
}

bool RelationalState::matches(const FactPattern& pattern) const {
  if (!pattern.hasVariables()) {
    const Fact* fact = find(pattern.fact().symbols);
    return fact && (!pattern.hasExtras() || pattern.matches(*fact));
  }
  return !query(pattern).empty();
}

std::vector<Fact> RelationalState::sortedFacts() const {
  std::vector<std::pair<std::string, Fact>> texts;
  texts.reserve(size());
  for (SlotId slot = 0; slot < slots_.size(); ++slot)
    if (slots_[slot].seq != 0) {
      Fact fact = buildFact(slot);
      std::string text = toString(fact);
      texts.emplace_back(std::move(text), std::move(fact));
    }
  std::sort(texts.begin(), texts.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Fact> facts;
  facts.reserve(texts.size());
  for (auto& entry : texts) facts.push_back(std::move(entry.second));
  return facts;
}

bool RelationalState::hasExtras(SlotId slot) const {
  const Fact* fact = slots_[slot].fact.load(std::memory_order_acquire);
  return fact && (!fact->params.empty() || fact->value);
}

std::vector<StateChange> RelationalState::takeChanges() {
  std::vector<StateChange> out;
  if (changes_.empty()) return out;
  out.reserve(changes_.size());
  // std::vector's allocator is not ours; the reserved block is still untouched, so it can take
  // the advice (a rule run may make 10^5 events at once).
  adviseHugePagesWithin(out.data(), out.capacity() * sizeof(StateChange));
  auto batch = std::make_shared<ChangeBatch>(symbols_);
  batch->starts.reserve(changes_.size() + 1);
  batch->ids.reserve(pendingIds_);
  for (const PendingChange& change : changes_) {
    // A removed fact, or one that went before the events were taken: its ids were copied.
    const bool idsCopied =
        change.snapshot == kIdsCopied || (change.snapshot == kNone && change.op == ChangeOp::Remove);
    if (idsCopied) {
      out.push_back({change.op, {batch, batch->add(removedIds_.data() + change.slot, change.arity)}});
    } else if (change.snapshot != kNone) {
      out.push_back({change.op, std::move(snapshots_[change.snapshot])});
    } else {
      Slot& s = slots_[change.slot];
      s.pendingAdd = kNone;
      if (hasExtras(change.slot))
        out.push_back({change.op, buildFact(change.slot)});
      else
        out.push_back({change.op, {batch, batch->add(s.data(), s.arity)}});
    }
  }
  changes_.clear();
  snapshots_.clear();
  removedIds_.clear();
  pendingIds_ = 0;
  return out;
}

std::vector<RelationalState::SlotId> RelationalState::slotsInOrder() const {
  std::vector<SlotId> live;
  live.reserve(size());
  for (SlotId slot = 0; slot < slots_.size(); ++slot)
    if (slots_[slot].seq != 0) live.push_back(slot);
  // Slots are taken in order until one is freed and reused: a state that only grew (a loaded
  // file) is in order already, and checking is one pass instead of a sort.
  auto earlier = [&](SlotId a, SlotId b) { return slots_[a].seq < slots_[b].seq; };
  if (!std::is_sorted(live.begin(), live.end(), earlier))
    std::sort(live.begin(), live.end(), earlier);
  return live;
}

void RelationalState::setJournaling(bool enabled) {
  journaling_ = enabled;
  if (!enabled) journal_.clear();
}

void RelationalState::takeJournal(Journal& into) {
  into.clear();
  std::swap(into, journal_);
}

}  // namespace relact::internal
