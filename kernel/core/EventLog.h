#pragma once
// Writers of the fact change stream: JSON lines for --events, a readable timeline for people.
#include <cstdio>
#include <string>

#include "core/Kernel.h"

namespace relact::internal {

/// {"t": 1.23, "op": "add", "fact": "(conv KOMO)"}, flushed after every line so that another
/// process can follow the file.
class JsonEventLog {
 public:
  explicit JsonEventLog(const std::string& path);  // throws InputError when it cannot be opened
  ~JsonEventLog();
  JsonEventLog(const JsonEventLog&) = delete;
  JsonEventLog& operator=(const JsonEventLog&) = delete;
  void write(const FactEvent& event);

 private:
  std::FILE* file_;
};

/// "    1.230  + (conv KOMO)": one line of the timeline, without the newline.
std::string timelineLine(const FactEvent& event);
/// The line, with a newline, flushed.
void printTimelineLine(std::FILE* out, const FactEvent& event);

std::string jsonEscape(const std::string& text);

}  // namespace relact::internal
