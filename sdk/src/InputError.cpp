#include "relact/InputError.h"

namespace relact {
namespace {

std::string located(const std::string& file, int line, int column, const std::string& message) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (line > 0 && column > 0) out += ":" + std::to_string(column);
  return out.empty() ? message : out + ": " + message;
}

}  // namespace

std::string oneLine(const std::string& text) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if ((c < 0x20 && c != '\t') || c == 0x7f)
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else
      out += static_cast<char>(c);
  }
  return out;
}

InputError::InputError(std::string file, int line, int column, const std::string& message,
                       std::string key)
    : std::runtime_error(oneLine(located(file, line, column, message))),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message),
      key_(std::move(key)) {}

// Out of line: the SDK library holds the class's type information for every plugin.
InputError::~InputError() = default;

}  // namespace relact
