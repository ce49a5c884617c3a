#pragma once
// Runs the relact command as a child process, with its output in files, for end-to-end tests.
#include <string>
#include <vector>
#include <sys/types.h>

namespace relact::test {

struct ProcessResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

class Subprocess {
 public:
  explicit Subprocess(const std::vector<std::string>& args);
  ~Subprocess();
  pid_t pid() const { return pid_; }
  void signal(int signum) const;
  bool running();
  /// Waits for the child; kills it after timeoutSeconds.
  ProcessResult wait(double timeoutSeconds = 120);

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
  std::string outFile_, errFile_;
};

ProcessResult runRelact(const std::vector<std::string>& args);
std::string readFile(const std::string& path);
/// An empty folder `relact-WHAT-PID` under the temporary directory (made anew; the test removes it).
std::string scratchDir(const std::string& what);
/// Polls `path` until it contains `text`; false after timeoutSeconds.
bool waitForText(const std::string& path, const std::string& text, double timeoutSeconds);

}  // namespace relact::test
