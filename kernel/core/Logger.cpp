#include "core/Logger.h"

namespace relact::internal {

const char* levelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}

void Logger::log(LogLevel level, const std::string& who, const std::string& message) {
  // Debug lines (a solver's every iteration) would drown the run's log: the kernel drops them.
  if (level < LogLevel::Info || (!out_ && !sink_ && observers_.empty())) return;
  double t = time_ ? time_() : 0.0;
  for (const Observer& observer : observers_) observer(t, level, who, message);
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.3f] %-7s ", t, levelName(level));
  std::string line = stamp + who + ": " + message;
  std::lock_guard<std::mutex> lock(mutex_);
  if (sink_) sink_(line);
  if (out_) {
    std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
  }
}

}  // namespace relact::internal
