#include "relational/RelationalState.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace relact::internal {

namespace {

std::atomic<std::uint64_t> nextIdentity{1};

bool isVariable(const std::string& symbol) {
  return symbol.size() > 1 && symbol[0] == '?';
}

constexpr std::uint32_t kMaxArity = 0xffff;

}  // namespace

std::size_t RelationalState::BucketKeyHash::operator()(const BucketKey& k) const {
  std::uint64_t h = (std::uint64_t{k.predicate} << 32 | k.symbol) * 0x9e3779b97f4a7c15ull;
  h ^= (h >> 31) + k.arityAndPosition * 0xff51afd7ed558ccdull;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

RelationalState::RelationalState() : tuples_(SlotTuple{&slots_}), identity_(nextIdentity++) {}

RelationalState::BucketKey RelationalState::keyOf(IdSpan tuple, std::uint32_t position) {
  return {tuple.data[0], tuple.data[position], tuple.size << 16 | position};
}

const RelationalState::Bucket* RelationalState::bucket(SymbolId predicate, std::uint32_t arity,
                                                       std::uint32_t position,
                                                       SymbolId symbol) const {
  auto it = buckets_.find({predicate, symbol, arity << 16 | position});
  return it == buckets_.end() ? nullptr : &it->second;
}

const std::vector<SymbolId>* RelationalState::predicatesWithArity(std::uint32_t arity) const {
  auto it = predicatesByArity_.find(arity);
  return it == predicatesByArity_.end() ? nullptr : &it->second;
}

bool RelationalState::lookupIds(const std::vector<std::string>& tuple,
                                std::vector<SymbolId>& ids) const {
  ids.clear();
  for (const std::string& symbol : tuple) {
    SymbolId id = symbols_.find(symbol);
    if (id == kNoSymbol) return false;
    ids.push_back(id);
  }
  return !ids.empty();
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
  for (const std::string& symbol : fact.symbols) ids.push_back(symbols_.intern(symbol));
  Fact copy = fact;
  copy.negated = false;
  return insert({ids.data(), static_cast<std::uint32_t>(ids.size())}, std::move(copy));
}

bool RelationalState::addTuple(IdSpan tuple, relact::Params params, std::optional<double> value) {
  Fact fact;
  fact.symbols.reserve(tuple.size);
  for (SymbolId id : tuple) fact.symbols.push_back(symbols_.name(id));
  fact.params = std::move(params);
  fact.value = value;
  return insert(tuple, std::move(fact));
}

bool RelationalState::insert(IdSpan tuple, Fact&& fact) {
  if (SlotId present = tuples_.find(tuple); present != kNoSlot) {
    Fact& old = slots_[present].fact;
    if (old == fact) return false;
    // Same tuple, new parameters or value: an update. Matching looks at tuples only, so the
    // rule engine's journal does not see it (it is no new activation, SPEC §3 refraction).
    snapshotPending(present);
    old.params = std::move(fact.params);
    old.value = fact.value;
    recordAdd(present);
    return true;
  }
  SlotId slot;
  if (!freeSlots_.empty()) {
    slot = freeSlots_.back();
    freeSlots_.pop_back();
  } else {
    slot = static_cast<SlotId>(slots_.size());
    slots_.emplace_back();
  }
  Slot& s = slots_[slot];
  s.arity = tuple.size;
  s.data.reset(new SymbolId[2 * tuple.size]);
  std::copy(tuple.begin(), tuple.end(), s.data.get());
  s.seq = nextSeq_++;
  s.fact = std::move(fact);
  link(slot);
  tuples_.insert(slot);
  if (journaling_) journal_.entries.push_back({ChangeOp::Add, slot, s.arity, s.seq});
  recordAdd(slot);
  return true;
}

void RelationalState::link(SlotId slot) {
  Slot& s = slots_[slot];
  IdSpan tuple{s.data.get(), s.arity};
  for (std::uint32_t position = 0; position < s.arity; ++position) {
    auto [it, isNew] = buckets_.try_emplace(keyOf(tuple, position));
    s.data[s.arity + position] = static_cast<SymbolId>(it->second.size());
    it->second.push_back(slot);
    if (isNew && position == 0) {
      auto& predicates = predicatesByArity_[s.arity];
      if (std::find(predicates.begin(), predicates.end(), tuple.data[0]) == predicates.end())
        predicates.push_back(tuple.data[0]);
    }
  }
}

void RelationalState::unlink(SlotId slot) {
  Slot& s = slots_[slot];
  IdSpan tuple{s.data.get(), s.arity};
  for (std::uint32_t position = 0; position < s.arity; ++position) {
    auto it = buckets_.find(keyOf(tuple, position));
    Bucket& b = it->second;
    SymbolId index = s.data[s.arity + position];
    SlotId moved = b.back();
    b[index] = moved;
    slots_[moved].data[slots_[moved].arity + position] = index;
    b.pop_back();
    if (b.empty()) buckets_.erase(it);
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
  tuples_.erase(tupleOf(slot));
  unlink(slot);
  snapshotPending(slot);
  if (recordChanges_) {
    changes_.push_back({ChangeOp::Remove, slot, static_cast<std::uint32_t>(snapshots_.size())});
    snapshots_.push_back(std::move(s.fact));
  }
  s.fact = Fact{};
  s.data.reset();
  s.seq = 0;
  s.arity = 0;
  freeSlots_.push_back(slot);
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
  if (!recordChanges_) return;
  slots_[slot].pendingAdd = static_cast<std::uint32_t>(changes_.size());
  changes_.push_back({ChangeOp::Add, slot, kNone});
}

void RelationalState::snapshotPending(SlotId slot) {
  Slot& s = slots_[slot];
  if (s.pendingAdd == kNone) return;
  changes_[s.pendingAdd].snapshot = static_cast<std::uint32_t>(snapshots_.size());
  snapshots_.push_back(s.fact);
  s.pendingAdd = kNone;
}

bool RelationalState::contains(const std::vector<std::string>& tuple) const {
  return find(tuple) != nullptr;
}

const Fact* RelationalState::find(const std::vector<std::string>& tuple) const {
  std::vector<SymbolId> ids;
  if (!lookupIds(tuple, ids)) return nullptr;
  SlotId slot = tuples_.find({ids.data(), static_cast<std::uint32_t>(ids.size())});
  return slot == kNoSlot ? nullptr : &slots_[slot].fact;
}

std::vector<const Fact*> RelationalState::query(const std::vector<std::string>& pattern) const {
  std::vector<const Fact*> found;
  auto arity = static_cast<std::uint32_t>(pattern.size());
  if (arity == 0 || arity > kMaxArity) return found;
  std::vector<SymbolId> ids(arity, kNoSymbol);
  // Positions of the same variable must hold the same symbol: first[i] is the first position
  // of the variable at i (or i itself).
  std::vector<std::uint32_t> first(arity);
  for (std::uint32_t i = 0; i < arity; ++i) {
    first[i] = i;
    const std::string& symbol = pattern[i];
    if (symbol == "_") continue;
    if (isVariable(symbol)) {
      for (std::uint32_t j = 0; j < i; ++j)
        if (pattern[j] == symbol) {
          first[i] = j;
          break;
        }
      continue;
    }
    ids[i] = symbols_.find(symbol);
    if (ids[i] == kNoSymbol) return found;
  }
  forEachCandidate(ids.data(), arity, [&](SlotId slot) {
    const SymbolId* tuple = slots_[slot].data.get();
    for (std::uint32_t i = 0; i < arity; ++i)
      if (tuple[i] != tuple[first[i]]) return true;
    found.push_back(&slots_[slot].fact);
    return true;
  });
  return found;
}

std::vector<Fact> RelationalState::sortedFacts() const {
  std::vector<std::pair<std::string, const Fact*>> texts;
  texts.reserve(size());
  for (const Slot& s : slots_)
    if (s.seq != 0) texts.emplace_back(toString(s.fact), &s.fact);
  std::sort(texts.begin(), texts.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Fact> facts;
  facts.reserve(texts.size());
  for (const auto& entry : texts) facts.push_back(*entry.second);
  return facts;
}

std::vector<StateChange> RelationalState::takeChanges() {
  std::vector<StateChange> out;
  out.reserve(changes_.size());
  for (const PendingChange& change : changes_) {
    if (change.snapshot != kNone) {
      out.push_back({change.op, std::move(snapshots_[change.snapshot])});
    } else {
      out.push_back({change.op, slots_[change.slot].fact});
      slots_[change.slot].pendingAdd = kNone;
    }
  }
  changes_.clear();
  snapshots_.clear();
  return out;
}

std::vector<RelationalState::SlotId> RelationalState::slotsInOrder() const {
  std::vector<SlotId> live;
  live.reserve(size());
  for (SlotId slot = 0; slot < slots_.size(); ++slot)
    if (slots_[slot].seq != 0) live.push_back(slot);
  std::sort(live.begin(), live.end(),
            [&](SlotId a, SlotId b) { return slots_[a].seq < slots_[b].seq; });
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
