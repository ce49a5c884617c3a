#pragma once
// Where the shell's lines come from: GNU readline on a terminal (prompt, line editing,
// history), or plain lines from a pipe or file (no prompt, nothing echoed). Both are driven by
// the shell's select() loop and print the kernel's output between the lines being typed.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/ShellOutput.h"

namespace relact::internal {

class LineEditor {
 public:
  using LineHandler = std::function<void(const std::string& line)>;
  virtual ~LineEditor() = default;

  /// Call when stdin is readable: reads what is there and calls the handler for every whole
  /// line.
  virtual void readAvailable() = 0;
  /// True after end of input (Ctrl+D on an empty line, or the end of the pipe).
  virtual bool atEnd() const = 0;
  /// Prints lines without garbling the line being typed (the prompt and text are redrawn).
  virtual void print(const std::vector<ShellLine>& lines) = 0;
  /// Ctrl+C: drops the line being typed and shows a fresh prompt.
  virtual void discardLine() = 0;
  /// Stops reading (no more prompt), saves the history. Safe to call from the line handler.
  virtual void close() = 0;
};

/// The words that may complete `word`, which starts at `start` in `line` (Tab).
using Completer = std::function<std::vector<std::string>(const std::string& line, int start,
                                                         const std::string& word)>;

/// readline on stdin/stdout. SIGINT is left to the caller (rl_catch_signals = 0). History is
/// read from and appended to `historyFile` unless it is empty. One instance at a time.
std::unique_ptr<LineEditor> makeReadlineEditor(const std::string& prompt,
                                               const std::string& historyFile,
                                               LineEditor::LineHandler handler,
                                               Completer completer);

/// Lines from a non-terminal stdin, one per '\n'.
std::unique_ptr<LineEditor> makePipeReader(LineEditor::LineHandler handler);

/// $RELACT_HISTORY if set (empty: no history file), else ~/.relact_history, else none.
std::string shellHistoryFile();

}  // namespace relact::internal
