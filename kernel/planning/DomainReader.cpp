#include "planning/DomainReader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "common/InputError.h"
#include "planning/RapSimulator.h"
#include "relational/FactParser.h"

namespace relact::internal {

namespace {

/// The keywords are declared implicitly: the original files declare them, newer ones need not.
constexpr const char* kKeywords[] = {"Terminate", "QUIT", "WAIT"};

class DomainReader {
 public:
  DomainReader(std::string_view text, const std::string& file) : parser_(text, file) {
    domain_.file = file;
    for (const char* keyword : kKeywords) declared_.insert(domain_.symbols->intern(keyword));
    domain_.terminate = domain_.symbols->intern("Terminate");
    domain_.quit = domain_.symbols->intern("QUIT");
  }

  Domain read() {
    for (skipSeparators(); !parser_.atEnd(); skipSeparators()) readItem();
    return std::move(domain_);
  }

 private:
  void skipSeparators() {
    for (parser_.skipSpace(); parser_.peek() == ',' || parser_.peek() == ';'; parser_.skipSpace())
      parser_.accept(parser_.peek());
  }

  void readItem() {
    std::size_t at = parser_.position();
    int line = parser_.line(), column = parser_.column();
    if (parser_.peek() == '(')
      parser_.fail("a fact outside START_STATE, a rule or REWARD (put initial facts in START_STATE { ... })");
    std::string word(parser_.readSymbol());
    if (word.empty())
      parser_.fail(std::string("expected a symbol, START_STATE, Rule, DecisionRule, REWARD or "
                               "FOL_World, found '") + parser_.peek() + "'");
    if (word == "START_STATE") return readStartState();
    if (word == "Rule") return readRule(false, line, column);
    if (word == "DecisionRule") return readRule(true, line, column);
    if (word == "REWARD") return readReward();
    if (word == "FOL_World") return readParameters();
    // A bare word declares a symbol; declaring one twice is harmless, as in the original.
    (void)at;
    SymbolId id = domain_.symbols->intern(word);
    if (declared_.insert(id).second) domain_.declared.push_back(id);
  }

  // ---- Facts and literals ---------------------------------------------------------------------

  struct Scope {
    const std::vector<std::string>* variables;
    bool isVariable(const std::string& s) const {
      return variables && std::find(variables->begin(), variables->end(), s) != variables->end();
    }
    std::uint32_t index(const std::string& s) const {
      return static_cast<std::uint32_t>(
          std::find(variables->begin(), variables->end(), s) - variables->begin());
    }
  };

  enum class Use { StartFact, Condition, Effect };

  Literal readLiteral(const Scope& scope, Use use) {
    parser_.skipSpace();
    std::size_t at = parser_.position();
    Literal literal;
    literal.line = parser_.line();
    literal.column = parser_.column();
    Fact fact = parser_.readFact();
    for (const std::string& symbol : fact.symbols) {
      if (scope.isVariable(symbol)) {
        literal.terms.push_back({true, scope.index(symbol)});
        continue;
      }
      SymbolId id = domain_.symbols->intern(symbol);
      if (!declared_.count(id))
        parser_.failAt(at, "symbol '" + symbol +
                               "' is not declared (declare it as a bare word before its use, or "
                               "list it among the rule's variables)");
      literal.terms.push_back({false, id});
    }
    literal.negated = fact.negated;
    literal.value = fact.value;
    if (fact.value && !std::isfinite(*fact.value))
      parser_.failAt(at, "the value of a fact must be a finite number");
    if (use == Use::StartFact && fact.negated)
      parser_.failAt(at, "a start fact cannot be negated");
    if (!fact.params.empty()) {
      if (use == Use::Condition)
        parser_.failAt(at, "a condition cannot carry parameters");
      if (!fact.value)
        parser_.failAt(at, "parameters (sd, min, max) belong to a go-fact with a value: " +
                               toString(fact));
      literal.duration = durationModel(fact, at);
    }
    if (use == Use::Effect && fact.negated && fact.value)
      parser_.failAt(at, "a removal cannot carry a value");
    return literal;
  }

  std::uint32_t durationModel(const Fact& fact, std::size_t at) {
    DurationModel model;
    for (const auto& [key, value] : fact.params.values()) {
      const double* number = std::get_if<double>(&value);
      if (key != "sd" && key != "min" && key != "max")
        parser_.failAt(at, "unknown parameter '" + key + "' of a go-fact (known: sd, min, max)");
      if (!number || !std::isfinite(*number))
        parser_.failAt(at, "parameter '" + key + "' of a go-fact must be a finite number");
    }
    double value = *fact.value;
    if (fact.params.has("sd")) {
      if (fact.params.has("min") || fact.params.has("max"))
        parser_.failAt(at, "a go-fact takes either sd or min and max, not both");
      model.kind = DurationModel::Kind::Normal;
      model.sd = std::get<double>(fact.params.values().at("sd"));
      if (model.sd < 0) parser_.failAt(at, "sd must not be negative");
    } else {
      if (!fact.params.has("min") || !fact.params.has("max"))
        parser_.failAt(at, "a uniform duration needs both min and max");
      double low = std::get<double>(fact.params.values().at("min"));
      double high = std::get<double>(fact.params.values().at("max"));
      if (low > high || low < 0) parser_.failAt(at, "a uniform duration needs 0 <= min <= max");
      model.kind = DurationModel::Kind::Uniform;
      model.low = low - value;
      model.high = high - value;
    }
    domain_.durations.push_back(model);
    return static_cast<std::uint32_t>(domain_.durations.size() - 1);
  }

  std::vector<Literal> readBlock(const Scope& scope, Use use, const char* what) {
    parser_.expect('{', std::string("to start the ") + what);
    std::vector<Literal> literals;
    for (skipSeparators(); !parser_.accept('}'); skipSeparators()) {
      if (parser_.atEnd()) parser_.fail(std::string("expected '}' to close the ") + what);
      literals.push_back(readLiteral(scope, use));
    }
    return literals;
  }

  /// Variables up to the first '{', separated by spaces, ',' or ';'.
  std::vector<std::string> readVariables() {
    std::vector<std::string> variables;
    for (skipSeparators(); parser_.peek() != '{'; skipSeparators()) {
      if (parser_.atEnd()) parser_.fail("expected '{' to start the condition block");
      std::size_t at = parser_.position();
      std::string name(parser_.readSymbol());
      if (name.empty())
        parser_.fail(std::string("expected a variable or '{', found '") + parser_.peek() + "'");
      if (std::find(variables.begin(), variables.end(), name) != variables.end())
        parser_.failAt(at, "variable '" + name + "' is declared twice");
      if (declared_.count(domain_.symbols->intern(name)))
        parser_.failAt(at, "variable '" + name + "' has the name of a declared symbol");
      variables.push_back(name);
      if (variables.size() > RapSimulator::kMaxVariables)
        parser_.failAt(at, "more than " + std::to_string(RapSimulator::kMaxVariables) +
                               " variables in one rule");
    }
    return variables;
  }

  // ---- Blocks ---------------------------------------------------------------------------------

  void readStartState() {
    Scope none{nullptr};
    for (Literal& literal : readBlock(none, Use::StartFact, "START_STATE block"))
      domain_.startState.push_back(std::move(literal));
  }

  void readRule(bool decision, int line, int column) {
    DomainRule rule;
    rule.line = line;
    rule.column = column;
    parser_.skipSpace();
    std::size_t nameAt = parser_.position();
    if (parser_.peek() != '{') rule.name = std::string(parser_.readSymbol());
    if (decision && rule.name.empty())
      parser_.fail("a DecisionRule needs a name: DecisionRule NAME { ... }");
    if (rule.name.empty())
      rule.name = "Rule@" + std::to_string(line);
    else if (!ruleNames_.insert(rule.name).second)
      parser_.failAt(nameAt, "rule name '" + rule.name + "' is used twice");
    parser_.expect('{', decision ? "after 'DecisionRule NAME'" : "after 'Rule'");
    rule.variables = readVariables();
    Scope scope{&rule.variables};
    rule.conditions = readBlock(scope, Use::Condition, "condition block");
    for (skipSeparators(); parser_.peek() == '{'; skipSeparators())
      rule.outcomes.push_back(readBlock(scope, Use::Effect, "effect block"));
    if (rule.outcomes.empty()) parser_.fail("expected '{' to start the effect block");
    std::size_t pAt = parser_.position();
    if (parser_.peek() != '}') {
      std::string key(parser_.readSymbol());
      if (key != "p")
        parser_.failAt(pAt, "expected '}' to close the rule or p=[...], found '" +
                                (key.empty() ? std::string(1, parser_.peek()) : key) + "'");
      parser_.expect('=', "after 'p'");
      rule.probabilities = readNumbers();
      checkProbabilities(rule, pAt);
    } else if (rule.outcomes.size() > 1) {
      parser_.failAt(pAt, "rule '" + rule.name + "' has " + std::to_string(rule.outcomes.size()) +
                              " effect blocks but no p=[...]");
    }
    parser_.expect('}', "to close the rule");
    if (rule.probabilities.empty()) rule.probabilities = {1.0};
    checkBindings(rule.variables, rule.conditions, &rule.outcomes, "rule '" + rule.name + "'",
                  line, column);
    (decision ? domain_.decisionRules : domain_.worldRules).push_back(std::move(rule));
  }

  void checkProbabilities(const DomainRule& rule, std::size_t at) {
    if (rule.probabilities.size() != rule.outcomes.size())
      parser_.failAt(at, "rule '" + rule.name + "': p has " +
                             std::to_string(rule.probabilities.size()) + " entries for " +
                             std::to_string(rule.outcomes.size()) + " effect blocks");
    double sum = 0;
    for (double p : rule.probabilities) {
      if (!(p >= 0 && p <= 1)) parser_.failAt(at, "rule '" + rule.name + "': p must be in [0, 1]");
      sum += p;
    }
    if (std::fabs(sum - 1) > 1e-6)
      parser_.failAt(at, "rule '" + rule.name + "': p sums to " + formatNumber(sum) + ", not 1");
  }

  std::vector<double> readNumbers() {
    parser_.expect('[', "to start the list of numbers");
    std::vector<double> numbers;
    for (skipSeparators(); !parser_.accept(']'); skipSeparators()) {
      if (parser_.atEnd()) parser_.fail("expected ']' to close the list of numbers");
      numbers.push_back(readNumber());
    }
    return numbers;
  }

  double readNumber() {
    parser_.skipSpace();
    std::size_t at = parser_.position();
    std::string_view word = parser_.readSymbol();
    double number = 0;
    const char* begin = word.data();
    if (!word.empty() && word[0] == '+') ++begin;
    auto result = std::from_chars(begin, word.data() + word.size(), number);
    if (word.empty() || result.ec != std::errc() || result.ptr != word.data() + word.size() ||
        !std::isfinite(number))
      parser_.failAt(at, "expected a number, found '" +
                             (word.empty() ? std::string(1, parser_.peek()) : std::string(word)) +
                             "'");
    return number;
  }

  /// Every variable is bound by a positive condition, except one that appears only in negated
  /// conditions (existential there, as in the kernel's rules). A variable in an effect or a
  /// value-less use must be bound.
  void checkBindings(const std::vector<std::string>& variables,
                     const std::vector<Literal>& conditions,
                     const std::vector<std::vector<Literal>>* outcomes, const std::string& what,
                     int line, int column) {
    std::vector<bool> bound(variables.size(), false), used(variables.size(), false);
    for (const Literal& c : conditions)
      for (const Term& t : c.terms)
        if (t.variable) {
          used[t.id] = true;
          if (!c.negated) bound[t.id] = true;
        }
    if (outcomes)
      for (const auto& block : *outcomes)
        for (const Literal& e : block)
          for (const Term& t : e.terms)
            if (t.variable && !bound[t.id])
              throw InputError(domain_.file, e.line, e.column,
                               what + ": variable '" + variables[t.id] +
                                   "' in an effect is not bound by any positive condition");
    for (std::size_t v = 0; v < variables.size(); ++v)
      if (!used[v])
        throw InputError(domain_.file, line, column,
                         what + ": variable '" + variables[v] + "' appears in no condition");
  }

  void readReward() {
    parser_.expect('{', "after 'REWARD'");
    for (skipSeparators(); !parser_.accept('}'); skipSeparators()) {
      if (parser_.atEnd()) parser_.fail("expected '}' to close REWARD");
      std::size_t at = parser_.position();
      std::string word(parser_.readSymbol());
      if (word != "tree")
        parser_.failAt(at, "expected 'tree' in REWARD, found '" +
                               (word.empty() ? std::string(1, parser_.peek()) : word) + "'");
      domain_.rewards.push_back(readTree());
    }
  }

  RewardTree readTree() {
    RewardTree tree;
    parser_.expect('{', "after 'tree'");
    for (skipSeparators(); !parser_.accept('}'); skipSeparators()) {
      if (parser_.atEnd()) parser_.fail("expected '}' to close the tree");
      std::size_t at = parser_.position();
      std::string word(parser_.readSymbol());
      if (word == "leaf") {
        tree.leaves.push_back(readLeaf());
      } else if (word == "weight") {
        parser_.expect('=', "after 'weight'");
        tree.weight = readNumber();
      } else {
        parser_.failAt(at, "expected 'leaf' or 'weight=' in a tree, found '" +
                               (word.empty() ? std::string(1, parser_.peek()) : word) + "'");
      }
    }
    return tree;
  }

  RewardLeaf readLeaf() {
    RewardLeaf leaf;
    parser_.skipSpace();
    int line = parser_.line(), column = parser_.column();
    parser_.expect('{', "after 'leaf'");
    leaf.variables = readVariables();
    Scope scope{&leaf.variables};
    leaf.conditions = readBlock(scope, Use::Condition, "leaf's condition block");
    bool haveReward = false;
    for (skipSeparators(); !parser_.accept('}'); skipSeparators()) {
      std::size_t at = parser_.position();
      std::string key(parser_.readSymbol());
      if (key != "r")
        parser_.failAt(at, "expected 'r=' or '}' in a leaf, found '" +
                               (key.empty() ? std::string(1, parser_.peek()) : key) + "'");
      parser_.expect('=', "after 'r'");
      leaf.reward = readNumber();
      haveReward = true;
    }
    if (!haveReward) throw InputError(domain_.file, line, column, "a leaf needs r=NUMBER");
    checkBindings(leaf.variables, leaf.conditions, nullptr, "reward leaf", line, column);
    return leaf;
  }

  void readParameters() {
    parser_.expect('{', "after 'FOL_World'");
    WorldParameters& p = domain_.parameters;
    for (skipSeparators(); !parser_.accept('}'); skipSeparators()) {
      if (parser_.atEnd()) parser_.fail("expected '}' to close FOL_World");
      std::size_t at = parser_.position();
      std::string key(parser_.readSymbol());
      if (key.empty()) parser_.fail(std::string("expected a parameter, found '") + parser_.peek() + "'");
      parser_.skipSpace();
      if (key == "hasWait") {
        p.hasWait = true;
        if (!parser_.accept('=')) continue;  // a bare key is true, as in the original
        parser_.skipSpace();
        std::size_t valueAt = parser_.position();
        std::string_view word = parser_.readSymbol();
        if (word != "true" && word != "false" && word != "1" && word != "0")
          parser_.failAt(valueAt, "hasWait must be true or false, not '" + std::string(word) + "'");
        p.hasWait = word == "true" || word == "1";
        continue;
      }
      parser_.expect('=', ("after '" + key + "'").c_str());
      double value = readNumber();
      if (key == "gamma") {
        if (!(value > 0 && value <= 1)) parser_.failAt(at, "gamma must be in (0, 1]");
        p.gamma = value;
      } else if (key == "stepCost") {
        p.stepCost = value;
      } else if (key == "timeCost") {
        p.timeCost = value;
      } else if (key == "deadEndCost") {
        p.deadEndCost = value;
      } else if (key == "maxHorizon") {
        if (value < 1 || value != std::floor(value) || value > 1e6)
          parser_.failAt(at, "maxHorizon must be a whole number from 1 to 1000000");
        p.maxHorizon = static_cast<int>(value);
      } else {
        parser_.failAt(at, "unknown FOL_World parameter '" + key +
                               "' (known: hasWait, gamma, stepCost, timeCost, deadEndCost, "
                               "maxHorizon)");
      }
    }
  }

  FactParser parser_;
  Domain domain_;
  std::unordered_set<SymbolId> declared_;
  std::unordered_set<std::string> ruleNames_;
};

}  // namespace

Domain parseDomain(std::string_view text, const std::string& fileName) {
  // The original separates items with ';' as with ','; the fact reader takes ';' for part of a
  // symbol, so it becomes a space (same length: columns stay right). Domains carry no strings.
  std::string separated(text);
  for (char& c : separated)
    if (c == ';') c = ' ';
  return DomainReader(separated, fileName).read();
}

Domain loadDomain(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "loadDomain: cannot open the domain file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseDomain(buffer.str(), path);
}

}  // namespace relact::internal
