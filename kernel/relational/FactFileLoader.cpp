#include "relational/FactFileLoader.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include "relational/FactParser.h"
#include "relational/HugePageAllocator.h"

namespace relact::internal {

namespace {

// A parsed text is one stream of 32-bit words, 4 + 4 * arity bytes a plain fact: its arity,
// then its interned ids; a fact with parameters, a value or '!' is one word, kExtras | index
// into the extras. (A separate tuple record of offset, arity and extras index was 12 more
// bytes a fact: 12 MB of a file of 10^6 facts.)
constexpr std::uint32_t kExtras = 0x80000000u;
// Longer tuples take the checked path of RelationalState::add, which rejects absurd arities.
constexpr std::size_t kMaxDirectArity = 0xffff;
// Distinct (symbol, position) pairs are counted for positions below this; each occurrence
// further right counts as a pair of its own (an over-estimate, for rare long tuples).
constexpr std::size_t kTrackedPositions = 8;

/// The facts of a text, their tuples interned into the state's symbol table.
struct ParsedFacts {
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> stream;
  std::vector<Fact> extras;
  std::size_t facts = 0;
  /// Index keys the facts will make, at least: a new symbol makes a bucket at each position it
  /// occurs in (a symbol the state had is not counted; it is a hint).
  std::size_t newBuckets = 0;
};

/// An upper bound on the facts of a text: each starts with '('. Sizes the stream once.
std::size_t openingParentheses(std::string_view text) {
  std::size_t count = 0;
  if (text.empty()) return count;  // memchr must not see a null pointer
  for (const char* at = text.data();
       const void* found = std::memchr(at, '(', text.data() + text.size() - at); ++count)
    at = static_cast<const char*>(found) + 1;
  return count;
}

ParsedFacts parse(RelationalState& state, std::string_view text, const std::string& source) {
  FactParser parser(text, source);
  ParsedFacts parsed;
  // Most facts of a large file have three symbols; more only grows the stream as it fills.
  parsed.stream.reserve(4 * openingParentheses(text));
  const std::size_t symbolsBefore = state.symbols().size();
  std::vector<std::uint8_t> positionsSeen;  // of each new symbol: bit p, seen at position p
  std::vector<std::string_view> symbols;
  for (parser.skipSpace(); !parser.atEnd(); parser.skipSpace()) {
    Fact fact;
    parser.readFactParts(symbols, fact);
    ++parsed.facts;
    bool plain = fact.params.empty() && !fact.value && !fact.negated;
    if (!plain || symbols.size() > kMaxDirectArity) {
      fact.symbols.assign(symbols.begin(), symbols.end());
      parsed.stream.push_back(kExtras | static_cast<std::uint32_t>(parsed.extras.size()));
      parsed.extras.push_back(std::move(fact));
      continue;
    }
    // Interning before the whole text is known to be good adds symbols, never facts.
    parsed.stream.push_back(static_cast<std::uint32_t>(symbols.size()));
    for (std::size_t position = 0; position < symbols.size(); ++position) {
      SymbolId id = state.intern(symbols[position]);
      parsed.stream.push_back(id);
      if (id < symbolsBefore) continue;
      std::size_t fresh = id - symbolsBefore;
      if (fresh >= positionsSeen.size()) positionsSeen.resize(fresh + 1);
      if (position >= kTrackedPositions) {
        ++parsed.newBuckets;
      } else if (!(positionsSeen[fresh] >> position & 1)) {
        positionsSeen[fresh] |= static_cast<std::uint8_t>(1u << position);
        ++parsed.newBuckets;
      }
    }
  }
  return parsed;
}

constexpr std::size_t kLookahead = 8;

/// Prefetches the state's memory for the stream's fact at `word`; the next fact's word.
const std::uint32_t* prefetchNext(const RelationalState& state, const std::uint32_t* word,
                                  const std::uint32_t* end) {
  if (word == end) return end;
  if (*word & kExtras) return word + 1;
  std::uint32_t arity = *word;
  state.prefetchChange({word + 1, arity});
  return word + 1 + arity;
}

std::size_t apply(RelationalState& state, const ParsedFacts& parsed) {
  // The count misses keys of symbols the state had, or of a symbol under two predicates at one
  // position; one key too many would double the table just after it was sized.
  state.reserveBuckets(parsed.newBuckets + parsed.newBuckets / 32 + 64);
  state.reserveFacts(parsed.facts);
  std::size_t changed = 0;
  const std::uint32_t* word = parsed.stream.data();
  const std::uint32_t* end = word + parsed.stream.size();
  // The tables' cache misses are the load's cost: start those of the fact kLookahead ahead.
  const std::uint32_t* ahead = word;
  for (std::size_t i = 0; i < kLookahead; ++i) ahead = prefetchNext(state, ahead, end);
  while (word != end) {
    ahead = prefetchNext(state, ahead, end);
    if (*word & kExtras) {
      changed += state.apply(parsed.extras[*word++ & ~kExtras]);
      continue;
    }
    std::uint32_t arity = *word++;
    changed += state.addTuple({word, arity}, {}, std::nullopt);
    word += arity;
  }
  return changed;
}

}  // namespace

std::size_t applyFactText(RelationalState& state, std::string_view text,
                          const std::string& source) {
  return apply(state, parse(state, text, source));
}

std::size_t applyFactFile(RelationalState& state, const std::string& path) {
  ParsedFacts parsed;
  {
    // The text goes before the facts go in: the interned symbols hold what is needed of it.
    const std::string text = readTextFile(path, "applyFactFile");
    parsed = parse(state, text, path);
  }
  return apply(state, parsed);
}

}  // namespace relact::internal
