#include "core/EventLog.h"

#include "common/InputError.h"

namespace relact::internal {

std::string jsonEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 2);
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out;
}

JsonEventLog::JsonEventLog(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw InputError(path, 0, 0, "cannot open the events file for writing");
}

JsonEventLog::~JsonEventLog() {
  if (file_) std::fclose(file_);
}

void JsonEventLog::write(const FactEvent& event) {
  std::fprintf(file_, "{\"t\": %.6f, \"op\": \"%s\", \"fact\": \"%s\"}\n", event.time,
               event.op == ChangeOp::Add ? "add" : "del", jsonEscape(event.fact).c_str());
  std::fflush(file_);
}

std::string timelineLine(const FactEvent& event) {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%9.3f  %c ", event.time,
                event.op == ChangeOp::Add ? '+' : '-');
  return stamp + event.fact;
}

void printTimelineLine(std::FILE* out, const FactEvent& event) {
  std::fprintf(out, "%s\n", timelineLine(event).c_str());
  std::fflush(out);
}

}  // namespace relact::internal
