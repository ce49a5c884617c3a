#pragma once
// The kernel side of one activity instance. Implemented by the kernel; every method is safe to
// call from any thread. Methods report errors by return value so that no exception ever
// crosses the boundary between the kernel and a plugin library.
#include <string>
#include <vector>

namespace relact {

class World;

enum class LogLevel { Debug, Info, Warning, Error };

class ActivityContext {
 public:
  virtual ~ActivityContext() = default;
  /// Adds a fact, or removes it when the text ends in '!'. Returns "" or an error message.
  virtual std::string applyFact(const std::string& text) = 0;
  /// 1 if the fact holds, 0 if not, -1 on a malformed text (message in *error).
  virtual int truth(const std::string& text, std::string* error) = 0;
  /// Facts matching a pattern (variables are symbols starting with '?', '_' is a wildcard).
  virtual std::vector<std::string> query(const std::string& pattern, std::string* error) = 0;
  /// Sets this activity's state fact; message, when not empty, becomes its msg parameter.
  virtual void setState(int statenum, const std::string& message) = 0;
  /// The simulated world, or nullptr in a scenario without one.
  virtual World* world() = 0;
  /// Kernel time in seconds (simulation time in lockstep).
  virtual double time() const = 0;
  virtual void log(LogLevel level, const std::string& message) = 0;
  /// A path from a parameter: input files are relative to the scenario file, outputs to --out.
  virtual std::string resolvePath(const std::string& path, bool output) const = 0;
};

}  // namespace relact
