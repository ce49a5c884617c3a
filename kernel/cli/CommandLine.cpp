#include "cli/CommandLine.h"

#include <algorithm>

namespace relact::internal {

bool CommandLine::hasSwitch(const std::string& name) const {
  return std::find(switches.begin(), switches.end(), name) != switches.end();
}

std::string CommandLine::value(const std::string& name, const std::string& fallback) const {
  auto it = options.find(name);
  return it == options.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
  auto it = options.find(name);
  return it == options.end() ? std::vector<std::string>{} : it->second;
}

CommandLine parseCommandLine(int argc, char** argv, const std::vector<std::string>& valued,
                             const std::vector<std::string>& switches) {
  CommandLine cl;
  if (argc < 2) throw UsageError("no command given");
  cl.command = argv[1];
  auto contains = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      cl.positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string inlineValue;
    bool hasInline = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
      hasInline = true;
    }
    if (contains(valued, name)) {
      if (!hasInline && i + 1 >= argc) throw UsageError("--" + name + " needs a value");
      cl.options[name].push_back(hasInline ? inlineValue : argv[++i]);
    } else if (contains(switches, name) && !hasInline) {
      cl.switches.push_back(name);
    } else {
      throw UsageError("unknown option --" + name + " for '" + cl.command + "'");
    }
  }
  return cl;
}

}  // namespace relact::internal
