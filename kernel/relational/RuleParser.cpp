#include "relational/RuleParser.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/InputError.h"
#include "relational/FactParser.h"

namespace relact::internal {

namespace {

// ---- YAML ---------------------------------------------------------------------------------

[[noreturn]] void failAt(const YAML::Node& node, const std::string& file, const std::string& what) {
  YAML::Mark mark = node.Mark();
  throw InputError(file, mark.line + 1, mark.column + 1, what);
}

std::string scalarOf(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsScalar()) failAt(node, file, what + " must be a string");
  return node.Scalar();
}

/// A fact from a YAML scalar; a parse error points into the file at the fact's column.
Fact factOf(const YAML::Node& node, const std::string& file, const std::string& what) {
  std::string text = scalarOf(node, file, what);
  try {
    return parseFact(text, file);
  } catch (const InputError& e) {
    YAML::Mark mark = node.Mark();
    int quote = node.Tag() == "!" ? 1 : 0;  // a quoted scalar starts one column before its text
    throw InputError(file, mark.line + 1, mark.column + quote + e.column(),
                     what + ": " + e.message());
  }
}

std::vector<Fact> factsOf(const YAML::Node& node, const std::string& file,
                          const std::string& what) {
  std::vector<Fact> facts;
  if (node.IsScalar()) {
    facts.push_back(factOf(node, file, what));
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      facts.push_back(factOf(node[i], file, what + "[" + std::to_string(i) + "]"));
  } else if (!node.IsNull()) {
    failAt(node, file, what + " must be a list of facts");
  }
  return facts;
}

Rule ruleOf(const YAML::Node& node, std::size_t index, const std::string& file) {
  std::string where = "rules[" + std::to_string(index) + "]";
  if (!node.IsMap())
    failAt(node, file, where + " must be a map with keys name, vars, if, then, max_fires");
  Rule rule;
  rule.origin = file + ":" + std::to_string(node.Mark().line + 1);
  bool haveThen = false;
  for (const auto& entry : node) {
    std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    const YAML::Node& value = entry.second;
    if (key == "name") {
      rule.name = scalarOf(value, file, where + ".name");
    } else if (key == "vars") {
      if (value.IsScalar()) {
        rule.vars.push_back(value.Scalar());
      } else if (value.IsSequence()) {
        for (std::size_t i = 0; i < value.size(); ++i)
          rule.vars.push_back(scalarOf(value[i], file, where + ".vars[" + std::to_string(i) + "]"));
      } else {
        failAt(value, file, where + ".vars must be a list of variable names");
      }
    } else if (key == "if") {
      rule.conditions = factsOf(value, file, where + ".if");
    } else if (key == "then") {
      rule.effects = factsOf(value, file, where + ".then");
      haveThen = true;
    } else if (key == "max_fires") {
      int count = 0;
      if (!value.IsScalar() || !YAML::convert<int>::decode(value, count))
        failAt(value, file, where + ".max_fires must be an integer");
      rule.maxFires = count;
    } else {
      failAt(entry.first, file,
             where + ": unknown key '" + key + "' (known: name, vars, if, then, max_fires)");
    }
  }
  if (!haveThen) failAt(node, file, where + ": a rule needs 'then' (its effects)");
  if (rule.name.empty()) rule.name = where;
  if (std::string problem = checkRule(rule); !problem.empty()) failAt(node, file, problem);
  return rule;
}

// ---- The original format ------------------------------------------------------------------

std::string baseName(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

class RuleTextReader {
 public:
  RuleTextReader(std::string_view text, const std::string& source)
      : parser_(text, source), source_(source) {}

  RuleSet read() {
    RuleSet rules;
    for (parser_.skipSpace(); !parser_.atEnd(); parser_.skipSpace()) {
      if (parser_.peek() == '(') {
        Fact fact = parser_.readFact();
        if (fact.negated) parser_.fail("a fact in a rule file cannot be negated");
        rules.addFact(std::move(fact));
        continue;
      }
      std::size_t at = parser_.position();
      int line = parser_.line(), column = parser_.column();
      std::string_view word = parser_.readSymbol();
      if (word != "Rule")
        parser_.failAt(
            at, "expected a fact '(...)' or 'Rule {', found '" +
                    std::string(word.empty() ? std::string(1, parser_.peek()) : std::string(word)) +
                    "'");
      Rule rule = readRule(line);
      if (rules.find(rule.name))
        throw InputError(source_, line, column, "rule name '" + rule.name + "' is used twice");
      if (std::string problem = checkRule(rule); !problem.empty())
        throw InputError(source_, line, column, problem);
      rules.add(std::move(rule));
    }
    return rules;
  }

 private:
  Rule readRule(int line) {
    Rule rule;
    rule.origin = source_ + ":" + std::to_string(line);
    parser_.skipSpace();
    if (parser_.peek() != '{') rule.name = std::string(parser_.readSymbol());
    if (rule.name.empty()) rule.name = baseName(source_) + ":" + std::to_string(line);
    parser_.expect('{', "after 'Rule'");
    for (parser_.skipSpace(); parser_.peek() != '{'; parser_.skipSpace()) {
      if (parser_.accept(',')) continue;
      if (parser_.atEnd()) parser_.fail("expected '{' to start the condition block");
      std::string_view var = parser_.readSymbol();
      if (var.empty())
        parser_.fail(std::string("expected a variable or '{', found '") + parser_.peek() + "'");
      rule.vars.emplace_back(var);
    }
    rule.conditions = readBlock("condition", nullptr);
    std::vector<Located> effects;
    rule.effects = readBlock("effect", &effects);
    parser_.expect('}', "to close the Rule");
    checkEffectVariables(rule, effects);
    return rule;
  }

  struct Located {
    int line, column;
  };

  std::vector<Fact> readBlock(const char* what, std::vector<Located>* where) {
    parser_.expect('{', std::string("to start the ") + what + " block");
    std::vector<Fact> facts;
    for (parser_.skipSpace(); !parser_.accept('}'); parser_.skipSpace()) {
      if (parser_.atEnd())
        parser_.fail(std::string("expected '}' to close the ") + what + " block");
      if (where) where->push_back({parser_.line(), parser_.column()});
      facts.push_back(parser_.readFact());
    }
    return facts;
  }

  // The original stopped the process on an unbound variable; here it is an error at the effect.
  void checkEffectVariables(const Rule& rule, const std::vector<Located>& where) {
    for (std::size_t i = 0; i < rule.effects.size(); ++i) {
      for (const std::string& symbol : rule.effects[i].symbols) {
        if (!rule.isVariable(symbol)) continue;
        bool bound =
            std::any_of(rule.conditions.begin(), rule.conditions.end(), [&](const Fact& c) {
              return !c.negated &&
                     std::find(c.symbols.begin(), c.symbols.end(), symbol) != c.symbols.end();
            });
        if (!bound)
          throw InputError(source_, where[i].line, where[i].column,
                           "rule '" + rule.name + "': variable '" + symbol + "' in effect " +
                               toString(rule.effects[i]) +
                               " is not bound by any positive condition");
      }
    }
  }

  FactParser parser_;
  std::string source_;
};

}  // namespace

RuleSet parseRulesYaml(const YAML::Node& rulesNode, const std::string& file) {
  RuleSet rules;
  if (!rulesNode || rulesNode.IsNull()) return rules;
  if (!rulesNode.IsSequence()) failAt(rulesNode, file, "rules must be a list of rules");
  for (std::size_t i = 0; i < rulesNode.size(); ++i) {
    Rule rule = ruleOf(rulesNode[i], i, file);
    if (rules.find(rule.name))
      failAt(rulesNode[i], file,
             "rules[" + std::to_string(i) + "]: rule name '" + rule.name + "' is used twice");
    rules.add(std::move(rule));
  }
  return rules;
}

RuleSet parseRuleText(std::string_view text, const std::string& source) {
  return RuleTextReader(text, source).read();
}

RuleSet loadRuleFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "loadRuleFile: cannot open the rule file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseRuleText(buffer.str(), path);
}

}  // namespace relact::internal
