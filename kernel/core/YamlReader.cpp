#include "core/YamlReader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <yaml-cpp/depthguard.h>

namespace relact::internal {

YAML::Node YamlReader::loadFile() const {
  try {
    return YAML::LoadFile(file_);
  } catch (const YAML::BadFile&) {
    throw InputError(file_, 0, 0, "cannot read the file");
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp stops at its depth limit with the message "bad file", which misleads.
    throw InputError(file_, e.mark.line + 1, e.mark.column + 1,
                     "YAML nested too deeply (more than " + std::to_string(e.depth()) + " levels)");
  } catch (const YAML::Exception& e) {
    throw InputError(file_, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& message) const {
  YAML::Mark mark = at.Mark();
  if (mark.is_null()) throw InputError(file_, 0, 0, message);
  throw InputError(file_, mark.line + 1, mark.column + 1, message);
}

void YamlReader::checkKeys(const YAML::Node& map, const std::string& what,
                           std::initializer_list<const char*> allowed) const {
  expectMap(map, what);
  for (auto it = map.begin(); it != map.end(); ++it) {
    std::string key = it->first.Scalar();
    bool known = std::any_of(allowed.begin(), allowed.end(),
                             [&](const char* a) { return key == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail(it->first, "unknown key '" + key + "' in " + what + " (known keys: " + list + ")");
    }
  }
}

void YamlReader::expectMap(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node, what + " must be a map");
}

void YamlReader::expectSequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, what + " must be a list");
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number");
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, what + " must be a number, not '" + node.Scalar() + "'");
  }
  // .nan and .inf are YAML numbers, but no setting of a scenario means them.
  if (!std::isfinite(value))
    fail(node, what + " must be a finite number, not '" + node.Scalar() + "'");
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(node, what + " must be true or false, not '" + node.Scalar() + "'");
  }
}

std::string YamlReader::string(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a string");
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& what) const {
  expectSequence(node, what);
  std::vector<double> out;
  for (const auto& item : node) out.push_back(number(item, "each element of " + what));
  return out;
}

std::vector<std::string> YamlReader::strings(const YAML::Node& node,
                                             const std::string& what) const {
  if (node.IsScalar()) return {node.Scalar()};
  expectSequence(node, what);
  std::vector<std::string> out;
  for (const auto& item : node) out.push_back(string(item, "each element of " + what));
  return out;
}

}  // namespace relact::internal
