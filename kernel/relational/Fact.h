#pragma once
// A fact of the relational state (docs/facts-and-rules.md): a tuple of symbols, an optional
// parameter block, an optional number, and a removal mark.
#include <relact/Params.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace relact::internal {

struct Fact {
  /// The tuple: `(conv KOMO)` is {"conv", "KOMO"}. The first symbol is the predicate.
  std::vector<std::string> symbols;
  /// `{ tol=.01 }`
  relact::Params params;
  /// `(go a b)=2.5`
  std::optional<double> value;
  /// A trailing '!': as an effect "remove this fact", as a condition "no such fact".
  bool negated = false;

  /// "(conv KOMO)": the tuple only, without parameters, value or '!'.
  std::string tupleString() const;
};

bool operator==(const Fact& a, const Fact& b);
inline bool operator!=(const Fact& a, const Fact& b) {
  return !(a == b);
}

/// The full text of a fact, deterministic (parameters sorted by key) and exact: parseFact of it
/// gives back an equal fact (numbers print as the shortest text that reads back identically).
std::string toString(const Fact& fact);

/// The text of one parameter value: `0.01`, `[1, 2]`, `"a \"b\""`, `true`.
std::string toString(const relact::ParamValue& value);

/// The shortest decimal text that parses back to exactly `number` ("inf", "-inf", "nan" too).
std::string formatNumber(double number);

/// True if `text` can be a symbol: non-empty, no spaces, none of `(){}[]=,!"'`.
bool isSymbol(std::string_view text);

}  // namespace relact::internal
