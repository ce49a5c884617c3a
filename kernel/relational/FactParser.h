#pragma once
// Reads facts in the text syntax of docs/facts-and-rules.md:
//   (Control pos endeff objA){ tol=.01 PD=[1,1,1,10] name="objA" fast=true }
//   (go pickup objA objB)=2.5      (KOMO)!
#include <string>
#include <string_view>
#include <vector>

#include "relational/Fact.h"

namespace relact::internal {

/// One fact from a text. Throws InputError(source, 0, column, `fact "<text>": column N: <what>`)
/// on malformed input, with the 1-based column where the problem is.
Fact parseFact(std::string_view text, const std::string& source = "");

/// A file of facts: any number per line, separated by white space, '#' starts a comment.
/// Errors carry the line and column: `file:3:10: fact "(conv KOMO": expected ')'`.
std::vector<Fact> parseFacts(std::string_view text, const std::string& source);

/// parseFacts of a file's contents; InputError if the file cannot be read.
std::vector<Fact> loadFactFile(const std::string& path);

/// A whole file's text; InputError("<api>: cannot open the file") if it cannot be read.
std::string readTextFile(const std::string& path, const char* api);

/// A cursor over a text that reads facts and the tokens around them, tracking line and column.
/// The rule file reader builds on it.
class FactParser {
 public:
  /// `firstLine` 0 means "a single text": errors then name the column in the message and carry
  /// no line.
  FactParser(std::string_view text, std::string source, int firstLine = 1);

  /// Skips white space and, if enabled, '#' comments up to the end of the line.
  void skipSpace();
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }
  /// Consumes `c` if it is next (after no skipping).
  bool accept(char c);
  /// Skips space, then consumes `c` or fails with "expected 'c'".
  void expect(char c, std::string_view context);
  /// A symbol (may be empty if none is next).
  std::string_view readSymbol();
  /// A fact starting at the current position ('(' next).
  Fact readFact();
  /// readFact() without building the tuple's strings: `symbols` gets views into the text (valid
  /// while the text is), `fact` the parameters, value and '!' (its symbols stay empty).
  void readFactParts(std::vector<std::string_view>& symbols, Fact& fact);

  int line() const { return line_; }
  int column() const { return static_cast<int>(pos_ - lineStart_) + 1; }
  std::size_t position() const { return pos_; }
  void setComments(bool enabled) { comments_ = enabled; }

  /// Throws InputError at the current position (or at `at`, a position in the text).
  [[noreturn]] void fail(const std::string& what) const { failAt(pos_, what); }
  [[noreturn]] void failAt(std::size_t at, const std::string& what) const;

 private:
  void advance();
  void readParams(relact::Params& params);
  relact::ParamValue readValue();
  double readNumber(std::string_view context);
  std::string readQuoted();
  std::vector<double> readArray();
  /// True if a '{' at the current position opens a parameter block rather than a block of
  /// facts (`{ (a) (b) }` in the original rule format).
  bool paramBlockFollows() const;

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_;
  std::size_t lineStart_ = 0;
  bool singleText_;
  bool comments_ = true;
  std::size_t factStart_ = std::string_view::npos;
  std::vector<std::string_view> symbolViews_;  // reused by readFact()
};

}  // namespace relact::internal
