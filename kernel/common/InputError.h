#pragma once
// Bad input from a file or a text: names the file (or text), and line and column where known.
#include <stdexcept>
#include <string>

namespace relact::internal {

class InputError : public std::runtime_error {
 public:
  /// line and column are 1-based; 0 means unknown.
  InputError(std::string file, int line, int column, const std::string& message)
      : std::runtime_error(format(file, line, column, message)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        message_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, int line, int column,
                            const std::string& message) {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line);
    if (line > 0 && column > 0) out += ":" + std::to_string(column);
    return oneLine(out.empty() ? message : out + ": " + message);
  }
  /// A message quotes the user's text, which may hold line breaks or terminal controls: they
  /// are written as escapes (\n, \x1b) so that the message stays one line (tabs stay).
  static std::string oneLine(const std::string& text) {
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
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

}  // namespace relact::internal
