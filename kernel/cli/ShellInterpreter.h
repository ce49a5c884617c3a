#pragma once
// What one line typed at `relact shell` does: add or remove a fact, answer a query, list the
// state or the plugins, request a reload, hide or show facts in the timeline, print help, or
// quit. Runs on the thread that owns the
// terminal; talks to the kernel only through its thread-safe calls.
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/ShellTimelineFilter.h"
#include "core/Kernel.h"

namespace relact::internal {

class ShellInterpreter {
 public:
  enum class Next { Continue, Quit };
  /// `kernelRunning` tells whether the kernel thread still ticks (waits give up when not);
  /// `printKernelOutput` prints what the kernel queued, so that a reply comes after the log
  /// lines and fact changes that led to it.
  ShellInterpreter(Kernel& kernel, TimelineFilter& filter, std::function<bool()> kernelRunning,
                   std::function<void()> printKernelOutput, std::FILE* out, std::FILE* err);

  Next execute(const std::string& line);
  /// Tab: command names for the first word, else activity types and the symbols of the state;
  /// those starting with `word`, sorted.
  std::vector<std::string> completions(const std::string& line, int start,
                                       const std::string& word) const;

 private:
  /// A line that is neither a fact nor a query: a command word and its argument.
  Next runCommand(const std::string& line);
  void changeFact(const std::string& text);
  void query(const std::string& pattern);
  void printState();
  void printPlugins();
  void reload(const std::string& name);
  /// `wait (conv Timer t) [SECONDS]`: until a matching fact holds, SECONDS of kernel time pass
  /// (default 30) or Ctrl+C.
  void waitFor(const std::string& argument);
  void hide(const std::string& pattern);
  void show(const std::string& pattern);
  /// parseFact of a pattern typed with or without parentheses; prints the error if malformed.
  std::optional<Fact> parsePattern(const std::string& text);
  void printHelp();
  /// Returns once a whole tick has run after this call, so the change's consequences (a new
  /// activity's state fact, rules that fire) are printed before the next prompt.
  void waitForTick();
  void error(const std::string& message);
  bool knownPlugin(const std::string& name) const;

  Kernel& kernel_;
  TimelineFilter& filter_;
  std::function<bool()> kernelRunning_;
  std::function<void()> printKernelOutput_;
  std::FILE* out_;
  std::FILE* err_;
  int lineNumber_ = 0;
};

/// The text of `help`.
extern const char* const kShellHelp;

}  // namespace relact::internal
