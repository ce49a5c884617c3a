#include "relational/FactFileLoader.h"

#include <cstdint>
#include <vector>

#include "relational/FactParser.h"

namespace relact::internal {

namespace {

/// A parsed fact: its interned tuple in the shared id list, and its extras if it has any.
struct ParsedTuple {
  std::uint32_t offset;
  std::uint32_t arity;
  std::uint32_t extras;  // index into the facts with parameters, a value or '!'; kPlain if none
};
constexpr std::uint32_t kPlain = 0xffffffffu;
// Longer tuples take the checked path of RelationalState::add, which rejects absurd arities.
constexpr std::size_t kMaxDirectArity = 0xffff;

}  // namespace

namespace {

/// The facts of a text, their tuples interned into the state's symbol table.
struct ParsedFacts {
  std::vector<SymbolId> ids;
  std::vector<ParsedTuple> tuples;
  std::vector<Fact> extras;
  std::size_t newSymbols = 0;
};

ParsedFacts parse(RelationalState& state, std::string_view text, const std::string& source) {
  FactParser parser(text, source);
  ParsedFacts parsed;
  const std::size_t symbolsBefore = state.symbols().size();
  std::vector<std::string_view> symbols;
  for (parser.skipSpace(); !parser.atEnd(); parser.skipSpace()) {
    Fact fact;
    parser.readFactParts(symbols, fact);
    bool plain = fact.params.empty() && !fact.value && !fact.negated;
    if (!plain || symbols.size() > kMaxDirectArity) {
      fact.symbols.assign(symbols.begin(), symbols.end());
      parsed.tuples.push_back({0, 0, static_cast<std::uint32_t>(parsed.extras.size())});
      parsed.extras.push_back(std::move(fact));
      continue;
    }
    // Interning before the whole text is known to be good adds symbols, never facts.
    parsed.tuples.push_back({static_cast<std::uint32_t>(parsed.ids.size()),
                             static_cast<std::uint32_t>(symbols.size()), kPlain});
    for (std::string_view symbol : symbols) parsed.ids.push_back(state.intern(symbol));
  }
  parsed.newSymbols = state.symbols().size() - symbolsBefore;
  return parsed;
}

std::size_t apply(RelationalState& state, const ParsedFacts& parsed) {
  state.reserveBuckets(parsed.newSymbols);
  std::size_t changed = 0;
  for (const ParsedTuple& tuple : parsed.tuples) {
    if (tuple.extras != kPlain)
      changed += state.apply(parsed.extras[tuple.extras]);
    else
      changed += state.addTuple({parsed.ids.data() + tuple.offset, tuple.arity}, {}, std::nullopt);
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
