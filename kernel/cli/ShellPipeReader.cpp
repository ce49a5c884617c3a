// Lines from a pipe or file: no prompt and no echo, so `relact shell s.yaml < commands.txt`
// gives only the kernel's and the commands' output.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <utility>

#include "cli/ShellLineEditor.h"

namespace relact::internal {
namespace {

class PipeReader : public LineEditor {
 public:
  explicit PipeReader(LineHandler handler) : handler_(std::move(handler)) {}

  void readAvailable() override {
    char buffer[4096];
    const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
    if (n <= 0) {
      if (!pending_.empty() && !closed_) handler_(std::exchange(pending_, {}));
      atEnd_ = true;
      return;
    }
    pending_.append(buffer, static_cast<std::size_t>(n));
    for (auto end = pending_.find('\n'); end != std::string::npos && !closed_;
         end = pending_.find('\n')) {
      std::string line = pending_.substr(0, end);
      pending_.erase(0, end + 1);
      handler_(line);
    }
  }
  bool atEnd() const override { return atEnd_; }
  void print(const std::vector<ShellLine>& lines) override {
    for (const ShellLine& l : lines) {
      std::fprintf(l.stream, "%s\n", l.text.c_str());
      std::fflush(l.stream);
    }
  }
  void discardLine() override {}
  void close() override { closed_ = true; }

 private:
  LineHandler handler_;
  std::string pending_;
  bool atEnd_ = false;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<LineEditor> makePipeReader(LineEditor::LineHandler handler) {
  return std::make_unique<PipeReader>(std::move(handler));
}

}  // namespace relact::internal
