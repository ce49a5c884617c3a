#include "cli/ShellSession.h"

#include <pthread.h>
#include <sys/select.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "cli/ShellInterpreter.h"

namespace relact::internal {
namespace {

constexpr int kExitQuit = 0;
constexpr int kExitFailed = 1;
constexpr int kExitInterrupted = 130;

Kernel* g_kernel = nullptr;
const WakePipe* g_wake = nullptr;
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void onShellInterrupt(int) {
  // Async-signal-safe only: an atomic counter in the kernel, a flag and a write(2).
  if (g_kernel) g_kernel->requestInterrupt();
  g_interrupted = 1;
  if (g_wake) g_wake->notify();
}

extern "C" void onShellHangup(int) {
  if (g_kernel) g_kernel->requestReloadAll();  // as for `relact run`
}

/// SIGINT → kernel interrupt, SIGHUP → reload every plugin, for the lifetime of the session;
/// the old actions come back after.
class SignalForwarding {
 public:
  SignalForwarding(Kernel& kernel, const WakePipe& wake) {
    g_kernel = &kernel;
    g_wake = &wake;
    struct sigaction action {};
    sigemptyset(&action.sa_mask);
    action.sa_handler = onShellInterrupt;
    sigaction(SIGINT, &action, &previousInterrupt_);
    action.sa_handler = onShellHangup;
    sigaction(SIGHUP, &action, &previousHangup_);
  }
  ~SignalForwarding() {
    sigaction(SIGINT, &previousInterrupt_, nullptr);
    sigaction(SIGHUP, &previousHangup_, nullptr);
    g_kernel = nullptr;
    g_wake = nullptr;
  }

 private:
  struct sigaction previousInterrupt_ {};
  struct sigaction previousHangup_ {};
};

bool interactive() {
  return isatty(STDIN_FILENO) && isatty(STDOUT_FILENO);
}

int exitCodeFor(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::Stopped:
      return kExitQuit;
    case RunOutcome::Interrupted:
      return kExitInterrupted;
    default:
      return kExitFailed;
  }
}

}  // namespace

ShellSession::ShellSession(Kernel& kernel, ShellOutput& output, const WakePipe& wake,
                           TimelineFilter& filter, double timeout)
    : kernel_(kernel), output_(output), wake_(wake), filter_(filter), timeout_(timeout) {
  // The user leaves with quit: the goal and fail facts are reported (ShellScenarioWatch.h), an
  // idle kernel waits for the next fact.
  kernel_.monitor().setPolicy(StopPolicy::userDecides());
}

ShellSession::~ShellSession() {
  if (kernelThread_.joinable()) {
    kernel_.requestStop();
    kernelThread_.join();
  }
}

void ShellSession::startKernel() {
  // The kernel thread and the workers it starts block SIGINT and SIGHUP, so the signals reach
  // this thread and interrupt its select().
  sigset_t forwarded, previous;
  sigemptyset(&forwarded);
  sigaddset(&forwarded, SIGINT);
  sigaddset(&forwarded, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &forwarded, &previous);
  kernelThread_ = std::thread([this] {
    try {
      result_ = kernel_.run(timeout_);
    } catch (const std::exception& e) {
      result_ = {RunOutcome::Fail, e.what(), kernel_.time()};
    }
    kernelDone_.store(true);
    wake_.notify();
  });
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

int ShellSession::run() {
  SignalForwarding forwarding(kernel_, wake_);
  ShellInterpreter interpreter(
      kernel_, filter_, [this] { return !kernelDone_.load(); }, [this] { printPending(); }, stdout,
      stderr);
  auto handler = [&](const std::string& line) {
    const bool quit = interpreter.execute(line) == ShellInterpreter::Next::Quit;
    printPending();
    if (quit) {
      quit_ = true;
      editor_->close();
    }
  };
  if (interactive()) {
    std::fputs("relact shell: type help for the commands, quit or Ctrl+D to leave\n", stdout);
    editor_ = makeReadlineEditor("relact> ", shellHistoryFile(), handler,
                                 [&](const std::string& line, int start, const std::string& word) {
                                   return interpreter.completions(line, start, word);
                                 });
  } else {
    editor_ = makePipeReader(handler);
  }
  startKernel();
  while (true) {
    printPending();
    if (quit_ || kernelDone_.load() || editor_->atEnd()) break;
    waitForInput();
  }
  return finish();
}

void ShellSession::waitForInput() {
  fd_set readable;
  FD_ZERO(&readable);
  FD_SET(STDIN_FILENO, &readable);
  FD_SET(wake_.readFd(), &readable);
  const int n =
      select(std::max(STDIN_FILENO, wake_.readFd()) + 1, &readable, nullptr, nullptr, nullptr);
  if (n < 0) {
    if (errno != EINTR) {
      std::fprintf(stderr, "relact shell: select failed: %s\n", std::strerror(errno));
      quit_ = true;
    }
    return;  // the handler's byte is still in the pipe when it ran: the next select sees it
  }
  if (FD_ISSET(wake_.readFd(), &readable)) wake_.drain();
  if (g_interrupted) {
    g_interrupted = 0;
    editor_->discardLine();
  }
  if (FD_ISSET(STDIN_FILENO, &readable)) editor_->readAvailable();
}

void ShellSession::printPending() {
  std::vector<ShellLine> lines = output_.take();
  if (lines.empty()) return;
  editor_->print(lines);
}

int ShellSession::finish() {
  editor_->close();
  if (!kernelDone_.load()) kernel_.requestStop();
  kernelThread_.join();
  kernel_.shutdown();
  editor_->print(output_.take());
  std::fprintf(stderr, "relact: %s: %s (t = %.3f s)\n", toString(result_.outcome),
               result_.reason.c_str(), result_.time);
  return exitCodeFor(result_.outcome);
}

}  // namespace relact::internal
