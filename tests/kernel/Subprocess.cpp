#include "Subprocess.h"

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace relact::test {
namespace fs = std::filesystem;

namespace {
std::string tempFile(const char* what) {
  static int counter = 0;
  return (fs::temp_directory_path() / ("relact-test-" + std::to_string(getpid()) + "-" +
                                       std::to_string(counter++) + "." + what))
      .string();
}
}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratchDir(const std::string& what) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("relact-" + what + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

Subprocess::Subprocess(const std::vector<std::string>& args)
    : outFile_(tempFile("out")), errFile_(tempFile("err")) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, outFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, errFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
}

Subprocess::~Subprocess() {
  if (!done_) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
  }
  std::error_code ignored;
  fs::remove(outFile_, ignored);
  fs::remove(errFile_, ignored);
}

void Subprocess::signal(int signum) const { kill(pid_, signum); }

bool Subprocess::running() {
  if (done_) return false;
  pid_t r = waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) done_ = true;
  return !done_;
}

ProcessResult Subprocess::wait(double timeoutSeconds) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (!done_) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
    done_ = true;
  }
  ProcessResult r;
  r.exitCode = WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
  r.out = readFile(outFile_);
  r.err = readFile(errFile_);
  return r;
}

ProcessResult runRelact(const std::vector<std::string>& args) {
  std::vector<std::string> full = {RELACT_BINARY};
  full.insert(full.end(), args.begin(), args.end());
  return Subprocess(full).wait();
}

bool waitForText(const std::string& path, const std::string& text, double timeoutSeconds) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (readFile(path).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace relact::test
