#pragma once
// Bad input from a file or a text: names the file (or text), and line and column where known.
// Every configuration file relact reads (scenario, world, rules, KOMO specs) reports with it.
#include <stdexcept>
#include <string>

namespace relact {

/// `text` with line breaks and terminal controls written as escapes (\n, \r, \x1b; tabs stay),
/// so that a message quoting a user's file stays one line.
std::string oneLine(const std::string& text);

class InputError : public std::runtime_error {
 public:
  /// line and column are 1-based; 0 means unknown. `key` is the path of the offending key in
  /// the file (`kernel.rate_hz`, `objectives[0].frame`), empty when the error is not at a key.
  InputError(std::string file, int line, int column, const std::string& message,
             std::string key = "");
  ~InputError() override;

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
  std::string key_;
};

}  // namespace relact
