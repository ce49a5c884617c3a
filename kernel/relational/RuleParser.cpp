#include "relational/RuleParser.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/InputError.h"
#include "relational/FactParser.h"

namespace relact::internal {

namespace {

// ---- YAML ---------------------------------------------------------------------------------

/// A fact from a scalar; a parse error points into the file at the fact's column.
Fact factOf(const ConfigNode& node) {
  const std::string text = node.string();
  try {
    return parseFact(text, node.file());
  } catch (const InputError& e) {
    const int quote = node.quoted() ? 1 : 0;  // a quoted scalar starts one column before its text
    throw InputError(node.file(), node.line(), node.column() + quote + e.column() - 1,
                     node.name() + ": " + e.message(), node.path());
  }
}

std::vector<Fact> factsOf(const ConfigNode& node) {
  std::vector<Fact> facts;
  if (node.isScalar()) {
    facts.push_back(factOf(node));
  } else if (node.isList()) {
    for (const ConfigNode& item : node.items()) facts.push_back(factOf(item));
  } else if (!node.isNull()) {
    node.mustBe("a fact or a list of facts");
  }
  return facts;
}

Rule ruleOf(const ConfigNode& node) {
  node.checkKeys({"name", "vars", "if", "then", "max_fires"});
  node.require("then", "its effects");
  Rule rule;
  rule.origin = node.file() + ":" + std::to_string(node.line());
  if (node.has("name")) rule.name = node["name"].string();
  if (node.has("vars")) rule.vars = node["vars"].strings();
  if (node.has("if")) rule.conditions = factsOf(node["if"]);
  rule.effects = factsOf(node["then"]);
  if (node.has("max_fires")) rule.maxFires = node["max_fires"].integer();
  if (rule.name.empty()) rule.name = node.path();
  if (std::string problem = checkRule(rule); !problem.empty()) node.fail(problem);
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

RuleSet parseRulesYaml(const ConfigNode& rulesNode) {
  RuleSet rules;
  if (!rulesNode || rulesNode.isNull()) return rules;
  for (const ConfigNode& node : rulesNode.items()) {
    Rule rule = ruleOf(node);
    if (rules.find(rule.name))
      node.fail(node.name() + ": rule name '" + rule.name + "' is used twice");
    rules.add(std::move(rule));
  }
  return rules;
}

RuleSet parseRulesYaml(const YAML::Node& rulesNode, const std::string& file) {
  return parseRulesYaml(ConfigNode::fromYaml(rulesNode, file, "rules"));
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
