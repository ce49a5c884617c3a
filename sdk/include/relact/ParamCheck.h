#pragma once
// Checking a fact's parameter block against what an activity takes, so that a typo
// (`duraton=0.5`) or a wrong type (`duration="0.5"`) is an error instead of a silent default.
// ActivityS::checkParams makes this one line in a plugin's configure().
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "relact/Params.h"

namespace relact {

/// What a parameter's value must be. Array also takes a single number (an array of one).
enum class ParamType { Number, Array, String, Boolean };

/// One parameter an activity takes: `{"duration", ParamType::Number}`.
struct ParamSpec {
  std::string key;
  ParamType type;
};

/// "a number", "an array of numbers", "a string", "true or false".
inline const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::Number:
      return "a number";
    case ParamType::Array:
      return "an array of numbers";
    case ParamType::String:
      return "a string";
    case ParamType::Boolean:
      return "true or false";
  }
  return "?";
}

/// A value as it is written in a fact: 0.5, [1, 2], "objA", true.
inline std::string paramValueText(const ParamValue& value) {
  std::ostringstream out;
  out.precision(6);
  if (const auto* d = std::get_if<double>(&value)) {
    out << *d;
  } else if (const auto* a = std::get_if<std::vector<double>>(&value)) {
    out << "[";
    for (std::size_t i = 0; i < a->size(); ++i) out << (i ? ", " : "") << (*a)[i];
    out << "]";
  } else if (const auto* s = std::get_if<std::string>(&value)) {
    out << '"' << *s << '"';
  } else {
    out << (std::get<bool>(value) ? "true" : "false");
  }
  return out.str();
}

/// The kind of a value, for messages: "a number", "a string", ...
inline const char* paramValueKind(const ParamValue& value) {
  if (std::holds_alternative<double>(value)) return "a number";
  if (std::holds_alternative<std::vector<double>>(value)) return "an array";
  if (std::holds_alternative<std::string>(value)) return "a string";
  return "a boolean";
}

inline bool paramHasType(const ParamValue& value, ParamType type) {
  switch (type) {
    case ParamType::Number:
      return std::holds_alternative<double>(value);
    case ParamType::Array:
      return std::holds_alternative<std::vector<double>>(value) ||
             std::holds_alternative<double>(value);
    case ParamType::String:
      return std::holds_alternative<std::string>(value);
    case ParamType::Boolean:
      return std::holds_alternative<bool>(value);
  }
  return false;
}

/// Levenshtein distance: how many single-character edits turn a into b.
inline std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The name in `names` closest to `word` when it is a likely typo of it (at most 2 edits, and
/// fewer than half of the word's length), else "".
inline std::string closestName(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t bestDistance = 3;
  for (const std::string& name : names) {
    const std::size_t d = editDistance(word, name);
    if (d < bestDistance && 2 * d < std::max(word.size(), name.size())) {
      best = name;
      bestDistance = d;
    }
  }
  return best;
}

/// Why `params` do not fit `specs`, naming the activity, the key, the expected type and the
/// value ("Timer: parameter duration must be a number, got \"0.5\" (a string)"); "" when
/// they fit. Every key must be in specs; a key in specs may be absent.
inline std::string paramCheckError(const std::string& activity, const Params& params,
                                   const std::vector<ParamSpec>& specs) {
  for (const auto& entry : params.values()) {
    // Named copies, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const std::string& key = entry.first;
    const auto& value = entry.second;
    const auto spec =
        std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.key == key; });
    if (spec == specs.end()) {
      std::vector<std::string> keys;
      std::string known;
      for (const ParamSpec& s : specs) {
        keys.push_back(s.key);
        known += (known.empty() ? "" : ", ") + s.key + " (" + paramTypeName(s.type) + ")";
      }
      const std::string guess = closestName(key, keys);
      return activity + ": unknown parameter " + key + "=" + paramValueText(value) +
             (guess.empty() ? "" : "; did you mean " + guess + "?") + " (" + activity +
             (specs.empty() ? " takes no parameters)" : " takes " + known + ")");
    }
    if (!paramHasType(value, spec->type))
      return activity + ": parameter " + key + " must be " + paramTypeName(spec->type) + ", got " +
             paramValueText(value) + " (" + paramValueKind(value) + ")";
  }
  return {};
}

}  // namespace relact
