#pragma once
// The kernel's log: one line per message, stamped with kernel time, safe from any thread.
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "relact/ActivityContext.h"

namespace relact::internal {

/// "debug", "info", "warning", "error": as log lines and recordings name a level.
const char* levelName(LogLevel level);

class Logger {
 public:
  using TimeSource = std::function<double()>;
  explicit Logger(TimeSource time) : time_(std::move(time)) {}

  using Sink = std::function<void(const std::string& line)>;
  void setStream(std::FILE* out) { out_ = out; }
  /// Also hands every line to sink (tests, the shell).
  void setSink(Sink sink) { sink_ = std::move(sink); }
  /// Called with every message that passes the level, from the logging thread (the recorder).
  using Observer = std::function<void(double t, LogLevel, const std::string& who,
                                      const std::string& message)>;
  void addObserver(Observer observer) { observers_.push_back(std::move(observer)); }
  void log(LogLevel level, const std::string& who, const std::string& message);
  void info(const std::string& who, const std::string& m) { log(LogLevel::Info, who, m); }
  void warning(const std::string& who, const std::string& m) { log(LogLevel::Warning, who, m); }
  void error(const std::string& who, const std::string& m) { log(LogLevel::Error, who, m); }

 private:
  TimeSource time_;
  std::FILE* out_ = stderr;
  Sink sink_;
  std::vector<Observer> observers_;
  std::mutex mutex_;
};

}  // namespace relact::internal
