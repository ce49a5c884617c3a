#pragma once
// Readers of rules: the `rules:` list of a scenario (docs/facts-and-rules.md, YAML) and rule files
// in the original system's text format:
//   # blocks world
//   Rule { X, Y, { (on X Y) (clear X) } { (on X Y)! (inhand X) } }
//   (on a b)            facts may stand between the rules
#include <relact/ConfigNode.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

#include "relational/RuleSet.h"

namespace relact::internal {

/// The `rules:` sequence of a scenario: maps with keys name, vars, if, then, max_fires.
/// Unknown keys, wrong types and malformed facts are InputError with file, line and column.
/// Worded as every configuration file's mistakes (relact/ConfigNode.h).
RuleSet parseRulesYaml(const relact::ConfigNode& rulesNode);
/// The same for a node read with yaml-cpp (messages name it `rules`).
RuleSet parseRulesYaml(const YAML::Node& rulesNode, const std::string& file);

/// A text in the original format (`source` names it in errors and rule names).
RuleSet parseRuleText(std::string_view text, const std::string& source);

/// parseRuleText of a file. Rules get the name `<file name>:<line>` unless the file names them
/// (`Rule pickup { ... }`).
RuleSet loadRuleFile(const std::string& path);

}  // namespace relact::internal
