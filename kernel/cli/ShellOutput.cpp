#include "cli/ShellOutput.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

namespace relact::internal {

WakePipe::WakePipe() {
  if (pipe2(fds_, O_NONBLOCK | O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "shell: cannot create a pipe");
}

WakePipe::~WakePipe() {
  close(fds_[0]);
  close(fds_[1]);
}

void WakePipe::notify() const {
  // A full pipe already means "wake up"; the lost byte does not matter.
  const char byte = 1;
  [[maybe_unused]] ssize_t n = write(fds_[1], &byte, 1);
}

void WakePipe::drain() const {
  char buffer[256];
  while (read(fds_[0], buffer, sizeof buffer) > 0) {
  }
}

void ShellOutput::post(std::FILE* stream, std::string text) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.push_back({stream, std::move(text)});
  }
  wake_.notify();
}

std::vector<ShellLine> ShellOutput::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(lines_, {});
}

}  // namespace relact::internal
