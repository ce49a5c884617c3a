#pragma once
// Drives `relact shell` through a pseudo-terminal, as a person at a keyboard would: keys go in,
// and the output is read back as the lines a terminal would show.
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace relact::test {

/// The lines a terminal shows for `raw` output: \r returns to column 0, \n starts a line,
/// \b steps back, ESC [ n C / D move, ESC [ K erases to the end of the line; other escape
/// sequences (bracketed paste, colours) are dropped.
std::vector<std::string> screenLines(const std::string& raw);

/// A line without its leading kernel time stamp ("    1.230  + (x)" → "+ (x)", and
/// "[    1.230] info    kernel: m" → "info    kernel: m", "(t = 13.410 s)" → "(t = s)"), so that
/// expectations need no times.
std::string withoutTimeStamp(const std::string& line);

class PtyShell {
 public:
  /// Starts `program args...` on a new pseudo-terminal (200 columns), in `workDir`, with `env`
  /// added to the environment and TERM=xterm.
  PtyShell(const std::string& program, const std::vector<std::string>& args,
           const std::string& workDir, const std::map<std::string, std::string>& env);
  ~PtyShell();
  PtyShell(const PtyShell&) = delete;
  PtyShell& operator=(const PtyShell&) = delete;

  /// Writes keys: "text\r" is a line and Enter, "\x03" Ctrl+C, "\x1b[A" the up arrow.
  void type(const std::string& keys);
  /// Waits until a screen line after the last one matched equals `line` (time stamps removed
  /// on both sides); true then, false after timeoutSeconds.
  bool expectLine(const std::string& line, double timeoutSeconds = 60);
  /// Waits until some screen line after the last one matched contains `text`.
  bool expectContaining(const std::string& text, double timeoutSeconds = 60);
  /// Waits until the line still being written (the prompt and what is typed) equals `line`.
  bool expectTypedLine(const std::string& line, double timeoutSeconds = 60);
  /// Waits for the child to exit; its exit code, 128 + signal, or -1 after timeoutSeconds
  /// (the child is then killed).
  int waitForExit(double timeoutSeconds = 60);
  /// What the terminal shows, for failure messages.
  std::string screen() const;

 private:
  template <class Match>
  bool expect(Match match, double timeoutSeconds);
  enum class Read { Data, Nothing, Eof };
  /// Reads what the child wrote, waiting up to timeoutSeconds for something.
  Read readSome(double timeoutSeconds);

  pid_t pid_ = -1;
  int master_ = -1;
  bool exited_ = false;
  bool eof_ = false;
  int exitCode_ = -1;
  std::string raw_;
  std::size_t nextLine_ = 0;
};

}  // namespace relact::test
