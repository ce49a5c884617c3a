#include "PtyShell.h"

#include <pty.h>
#include <signal.h>
#include <sys/select.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <stdexcept>

namespace relact::test {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Cursor {
  std::vector<std::string> lines{std::string()};
  std::size_t column = 0;

  std::string& line() { return lines.back(); }
  void put(char c) {
    if (line().size() < column) line().resize(column, ' ');
    if (column < line().size())
      line()[column] = c;
    else
      line().push_back(c);
    ++column;
  }
  /// ESC [ params final: only the ones readline's redisplay uses matter here.
  void control(const std::string& params, char final) {
    const int n = params.empty() || params[0] == '?' ? 1 : std::max(1, std::atoi(params.c_str()));
    if (final == 'C') column += n;
    if (final == 'D') column -= std::min<std::size_t>(column, n);
    if (final == 'K' && column < line().size()) line().resize(column);
  }
};

}  // namespace

std::vector<std::string> screenLines(const std::string& raw) {
  Cursor cursor;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c == '\n') {
      cursor.lines.emplace_back();
      cursor.column = 0;
    } else if (c == '\r') {
      cursor.column = 0;
    } else if (c == '\b') {
      if (cursor.column > 0) --cursor.column;
    } else if (c == '\x1b' && i + 1 < raw.size() && raw[i + 1] == '[') {
      std::size_t end = i + 2;
      while (end < raw.size() && !(raw[end] >= '@' && raw[end] <= '~')) ++end;
      if (end < raw.size()) cursor.control(raw.substr(i + 2, end - i - 2), raw[end]);
      i = end;
    } else if (c == '\x1b') {
      ++i;  // a two-character escape such as ESC = (keypad mode)
    } else if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') {
      cursor.put(c);
    }
  }
  return cursor.lines;
}

std::string withoutTimeStamp(const std::string& line) {
  static const std::regex timeline(R"(^\s*-?[0-9]+\.[0-9]{3}  )");
  static const std::regex log(R"(^\[\s*-?[0-9]+\.[0-9]{3}\] )");
  std::string out = std::regex_replace(line, timeline, "", std::regex_constants::format_first_only);
  out = std::regex_replace(out, log, "", std::regex_constants::format_first_only);
  static const std::regex runTime(R"(\(t = [0-9.]+ s\))");
  out = std::regex_replace(out, runTime, "(t = s)");
  const auto last = out.find_last_not_of(' ');
  return last == std::string::npos ? std::string() : out.substr(0, last + 1);
}

PtyShell::PtyShell(const std::string& program, const std::vector<std::string>& args,
                   const std::string& workDir, const std::map<std::string, std::string>& env) {
  struct winsize size {};
  size.ws_row = 50;
  size.ws_col = 200;
  pid_ = forkpty(&master_, nullptr, nullptr, &size);
  if (pid_ < 0) throw std::runtime_error(std::string("forkpty: ") + std::strerror(errno));
  if (pid_ == 0) {
    if (chdir(workDir.c_str()) != 0) _exit(126);
    setenv("TERM", "xterm", 1);
    for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
}

PtyShell::~PtyShell() {
  if (!exited_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (master_ >= 0) close(master_);
}

void PtyShell::type(const std::string& keys) {
  for (std::size_t done = 0; done < keys.size();) {
    const ssize_t n = write(master_, keys.data() + done, keys.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("write to the pty: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

PtyShell::Read PtyShell::readSome(double timeoutSeconds) {
  if (eof_) return Read::Eof;
  fd_set readable;
  FD_ZERO(&readable);
  FD_SET(master_, &readable);
  struct timeval wait {};
  wait.tv_sec = static_cast<long>(timeoutSeconds);
  wait.tv_usec = static_cast<long>((timeoutSeconds - static_cast<double>(wait.tv_sec)) * 1e6);
  if (select(master_ + 1, &readable, nullptr, nullptr, &wait) <= 0) return Read::Nothing;
  char buffer[4096];
  const ssize_t n = read(master_, buffer, sizeof buffer);
  if (n <= 0) {  // EIO: the child closed the terminal
    eof_ = true;
    return Read::Eof;
  }
  raw_.append(buffer, static_cast<std::size_t>(n));
  return Read::Data;
}

template <class Match>
bool PtyShell::expect(Match match, double timeoutSeconds) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    const std::vector<std::string> lines = screenLines(raw_);
    // The last line may still grow (it is the prompt, or half written) until the child moves
    // past it or closes the terminal.
    const std::size_t complete = eof_ ? lines.size() : lines.size() - 1;
    for (std::size_t i = nextLine_; i < complete; ++i) {
      if (match(lines[i])) {
        nextLine_ = i + 1;
        return true;
      }
    }
    const double left = timeoutSeconds - secondsSince(start);
    if (eof_ || left <= 0) return false;
    readSome(std::min(left, 0.2));
  }
}

bool PtyShell::expectLine(const std::string& line, double timeoutSeconds) {
  const std::string wanted = withoutTimeStamp(line);
  return expect([&](const std::string& l) { return withoutTimeStamp(l) == wanted; },
                timeoutSeconds);
}

bool PtyShell::expectContaining(const std::string& text, double timeoutSeconds) {
  return expect([&](const std::string& l) { return l.find(text) != std::string::npos; },
                timeoutSeconds);
}

bool PtyShell::expectTypedLine(const std::string& line, double timeoutSeconds) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    const std::vector<std::string> lines = screenLines(raw_);
    if (lines.size() > nextLine_ && lines.back() == line) return true;
    const double left = timeoutSeconds - secondsSince(start);
    if (eof_ || left <= 0) return false;
    readSome(std::min(left, 0.2));
  }
}

int PtyShell::waitForExit(double timeoutSeconds) {
  const auto start = std::chrono::steady_clock::now();
  while (!exited_) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (secondsSince(start) > timeoutSeconds) return -1;
    if (readSome(0.05) == Read::Eof) usleep(10000);
  }
  while (readSome(0.1) == Read::Data) {  // the rest of the output
  }
  return exitCode_;
}

std::string PtyShell::screen() const {
  std::string out;
  for (const std::string& l : screenLines(raw_)) out += l + "\n";
  return out;
}

}  // namespace relact::test
