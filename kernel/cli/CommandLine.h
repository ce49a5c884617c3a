#pragma once
// Parsing of `relact <command> [args] [--flags]`.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace relact::internal {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  std::string command;
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options;  ///< --name value (repeatable)
  std::vector<std::string> switches;                        ///< --name without value

  bool has(const std::string& name) const { return options.count(name) > 0; }
  bool hasSwitch(const std::string& name) const;
  std::string value(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> values(const std::string& name) const;
};

/// `valued` are the flags that take a value; others are switches. Throws UsageError.
CommandLine parseCommandLine(int argc, char** argv, const std::vector<std::string>& valued,
                             const std::vector<std::string>& switches);

}  // namespace relact::internal
