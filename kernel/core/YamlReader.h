#pragma once
// Typed access to a YAML document that reports every problem as an InputError with the file,
// line and column of the offending node.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "common/InputError.h"

namespace relact::internal {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  /// Parses a whole file; a syntax error names its line and column.
  YAML::Node loadFile() const;

  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  /// Every key of `map` must be one of `allowed`.
  void checkKeys(const YAML::Node& map, const std::string& what,
                 std::initializer_list<const char*> allowed) const;
  void expectMap(const YAML::Node& node, const std::string& what) const;
  void expectSequence(const YAML::Node& node, const std::string& what) const;

  double number(const YAML::Node& node, const std::string& what) const;
  bool boolean(const YAML::Node& node, const std::string& what) const;
  std::string string(const YAML::Node& node, const std::string& what) const;
  std::vector<double> numbers(const YAML::Node& node, const std::string& what) const;
  std::vector<std::string> strings(const YAML::Node& node, const std::string& what) const;

 private:
  std::string file_;
};

}  // namespace relact::internal
