#include "relational/FactParser.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/InputError.h"

namespace relact::internal {

namespace {

// The character classes as a table: a large fact file is mostly symbols, and std::isspace and
// a search of the delimiter list per character were a fifth of loading one.
struct CharClasses {
  bool space[256] = {};
  bool symbol[256] = {};
  constexpr CharClasses() {
    for (unsigned char c : std::string_view(" \t\n\v\f\r")) space[c] = true;  // std::isspace, "C"
    for (int c = 1; c < 256; ++c) symbol[c] = !space[c];
    for (unsigned char c : std::string_view("(){}[]=,!\"'")) symbol[c] = false;
  }
};
constexpr CharClasses kCharClasses;

bool isSpace(char c) {
  return kCharClasses.space[static_cast<unsigned char>(c)];
}

bool isSymbolChar(char c) {
  return kCharClasses.symbol[static_cast<unsigned char>(c)];
}

}  // namespace

FactParser::FactParser(std::string_view text, std::string source, int firstLine)
    : text_(text),
      source_(std::move(source)),
      line_(firstLine == 0 ? 1 : firstLine),
      singleText_(firstLine == 0) {}

void FactParser::advance() {
  if (text_[pos_] == '\n') {
    ++line_;
    lineStart_ = pos_ + 1;
  }
  ++pos_;
}

void FactParser::skipSpace() {
  while (!atEnd()) {
    char c = text_[pos_];
    if (isSpace(c)) {
      advance();
    } else if (c == '#' && comments_) {
      while (!atEnd() && text_[pos_] != '\n') advance();
    } else {
      break;
    }
  }
}

bool FactParser::accept(char c) {
  if (peek() != c || atEnd()) return false;
  advance();
  return true;
}

void FactParser::expect(char c, std::string_view context) {
  skipSpace();
  if (!accept(c)) {
    std::string what = std::string("expected '") + c + "'";
    if (!context.empty()) what += std::string(" ") + std::string(context);
    if (atEnd()) what += ", found the end of the text";
    fail(what);
  }
}

std::string_view FactParser::readSymbol() {
  std::size_t start = pos_;
  // No symbol character is a newline, so the line does not change.
  while (pos_ < text_.size() && isSymbolChar(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

void FactParser::failAt(std::size_t at, const std::string& what) const {
  // A fact cut short by the end of its line or text is reported at its last character:
  // `(conv KOMO` column 10.
  if (at > 0 && (at >= text_.size() || text_[at] == '\n') && text_[at - 1] != '\n') --at;
  // Name the fact (from its start to the end of its line) when inside one, else the line.
  std::size_t lineBegin = text_.rfind('\n', at == 0 ? 0 : at - 1);
  lineBegin = (lineBegin == std::string_view::npos || at == 0) ? 0 : lineBegin + 1;
  if (at < lineBegin) lineBegin = 0;
  std::size_t from =
      factStart_ != std::string_view::npos && factStart_ >= lineBegin && factStart_ <= at
          ? factStart_
          : lineBegin;
  std::size_t lineEnd = text_.find('\n', from);
  std::string_view shown = text_.substr(
      from, lineEnd == std::string_view::npos ? std::string_view::npos : lineEnd - from);
  while (!shown.empty() && isSpace(shown.back())) shown.remove_suffix(1);
  if (shown.size() > 80) shown = shown.substr(0, 80);
  int column = static_cast<int>(at - lineBegin) + 1;
  std::string message = std::string(factStart_ != std::string_view::npos ? "fact \"" : "\"") +
                        std::string(shown) + "\": ";
  if (singleText_) {
    message += "column " + std::to_string(column) + ": ";
    throw InputError(source_, 0, column, message + what);
  }
  // Line of `at`: count from the cursor's line back over newlines between `at` and pos_.
  int line = line_;
  for (std::size_t i = at; i < pos_ && i < text_.size(); ++i)
    if (text_[i] == '\n') --line;
  throw InputError(source_, line, column, message + what);
}

Fact FactParser::readFact() {
  Fact fact;
  std::vector<std::string_view>& symbols = symbolViews_;
  readFactParts(symbols, fact);
  fact.symbols.reserve(symbols.size());
  for (std::string_view symbol : symbols) fact.symbols.emplace_back(symbol);
  return fact;
}

void FactParser::readFactParts(std::vector<std::string_view>& symbols, Fact& fact) {
  symbols.clear();
  skipSpace();
  factStart_ = pos_;
  if (!accept('('))
    fail(atEnd() ? "expected a fact '(...)', found the end of the text"
                 : std::string("expected '(' to start a fact, found '") + peek() + "'");
  for (;;) {
    // The tuple stays on one line, so that a missing ')' is reported where it is missing.
    while (!atEnd() && isSpace(peek()) && peek() != '\n') advance();
    if (accept(')')) break;
    if (peek() == '\n') fail("expected ')'");
    std::string_view symbol = readSymbol();
    if (symbol.empty()) {
      if (atEnd()) fail("expected ')'");
      fail(std::string("expected a symbol or ')', found '") + peek() + "'");
    }
    symbols.push_back(symbol);
  }
  if (symbols.empty()) failAt(pos_ - 2, "a fact needs at least one symbol");
  bool haveParams = false;
  for (;;) {
    std::size_t before = pos_;
    int lineBefore = line_;
    std::size_t lineStartBefore = lineStart_;
    while (!atEnd() && isSpace(peek()) && peek() != '\n') advance();
    if (!haveParams && peek() == '{' && paramBlockFollows()) {
      readParams(fact.params);
      haveParams = true;
    } else if (!fact.value && peek() == '=') {
      advance();
      while (!atEnd() && isSpace(peek()) && peek() != '\n') advance();
      fact.value = readNumber("as the value of the fact");
    } else {
      pos_ = before;  // white space belongs to what follows
      line_ = lineBefore;
      lineStart_ = lineStartBefore;
      break;
    }
  }
  if (accept('!')) fact.negated = true;
  factStart_ = std::string_view::npos;
}

bool FactParser::paramBlockFollows() const {
  std::size_t i = pos_ + 1;
  while (i < text_.size() && isSpace(text_[i])) ++i;
  return i >= text_.size() || text_[i] != '(';
}

void FactParser::readParams(relact::Params& params) {
  advance();  // '{'
  for (;;) {
    skipSpace();
    if (accept('}')) return;
    if (accept(',')) continue;
    if (atEnd()) fail("expected '}' to close the parameters");
    std::size_t keyAt = pos_;
    std::string key(readSymbol());
    if (key.empty()) fail(std::string("expected a parameter name, found '") + peek() + "'");
    skipSpace();
    if (!accept('=')) fail("expected '=' after parameter '" + key + "'");
    skipSpace();
    relact::ParamValue value = readValue();
    if (params.has(key)) failAt(keyAt, "parameter '" + key + "' given twice");
    params.set(std::move(key), std::move(value));
  }
}

relact::ParamValue FactParser::readValue() {
  char c = peek();
  if (c == '"' || c == '\'') return readQuoted();
  if (c == '[') return readArray();
  if (atEnd() || !isSymbolChar(c)) fail("expected a parameter value");
  std::size_t start = pos_;
  std::string_view word = readSymbol();
  if (word == "true") return true;
  if (word == "false") return false;
  if (std::isalpha(static_cast<unsigned char>(word[0])) && word != "inf" && word != "nan")
    return std::string(word);  // a bare word, as the original format allowed: a string
  pos_ = start;
  return readNumber("as a parameter value");
}

double FactParser::readNumber(std::string_view context) {
  std::size_t start = pos_;
  std::string_view word = readSymbol();
  std::string_view digits = word;
  bool negative = false;
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) {
    negative = digits[0] == '-';
    digits.remove_prefix(1);
  }
  double number = 0;
  if (digits == "inf") {
    number = std::numeric_limits<double>::infinity();
  } else if (digits == "nan") {
    number = std::numeric_limits<double>::quiet_NaN();
  } else {
    auto result = std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (digits.empty() || result.ec == std::errc::invalid_argument ||
        result.ptr != digits.data() + digits.size())
      failAt(start, "expected a number " + std::string(context) + ", found '" +
                        std::string(word.empty() ? std::string_view(&text_[start], atEnd() ? 0 : 1)
                                                 : word) +
                        "'");
    if (result.ec == std::errc::result_out_of_range)
      failAt(start, "number '" + std::string(word) + "' is out of range");
  }
  return negative ? -number : number;
}

std::string FactParser::readQuoted() {
  std::size_t start = pos_;
  char quote = peek();
  advance();
  std::string out;
  for (;;) {
    if (atEnd()) failAt(start, std::string("unterminated string, expected a closing ") + quote);
    char c = peek();
    advance();
    if (c == quote) return out;
    if (c != '\\') {
      out += c;
      continue;
    }
    if (atEnd()) failAt(start, "unterminated string");
    char escaped = peek();
    switch (escaped) {
      case 'n':
        out += '\n';
        break;
      case 't':
        out += '\t';
        break;
      case 'r':
        out += '\r';
        break;
      case '\\':
      case '"':
      case '\'':
        out += escaped;
        break;
      default:
        fail(std::string("unknown escape '\\") + escaped + "' in a string");
    }
    advance();
  }
}

std::vector<double> FactParser::readArray() {
  advance();  // '['
  std::vector<double> numbers;
  for (;;) {
    skipSpace();
    if (accept(']')) return numbers;
    if (accept(',')) continue;
    if (atEnd()) fail("expected ']' to close the array");
    numbers.push_back(readNumber("in the array"));
  }
}

Fact parseFact(std::string_view text, const std::string& source) {
  FactParser parser(text, source, 0);
  parser.setComments(false);
  parser.skipSpace();
  Fact fact = parser.readFact();
  parser.skipSpace();
  if (!parser.atEnd())
    parser.fail(std::string("unexpected '") + parser.peek() + "' after the fact");
  return fact;
}

std::vector<Fact> parseFacts(std::string_view text, const std::string& source) {
  FactParser parser(text, source);
  std::vector<Fact> facts;
  for (parser.skipSpace(); !parser.atEnd(); parser.skipSpace()) facts.push_back(parser.readFact());
  return facts;
}

std::string readTextFile(const std::string& path, const char* api) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, std::string(api) + ": cannot open the file");
  // One read into a string of the file's size: no stream buffer copy (fact files get large).
  std::string text;
  if (in.seekg(0, std::ios::end)) {
    auto size = static_cast<std::streamoff>(in.tellg());
    if (size >= 0 && in.seekg(0, std::ios::beg)) {
      text.resize(static_cast<std::size_t>(size));
      in.read(text.data(), size);
      text.resize(static_cast<std::size_t>(in.gcount()));
      if (in.peek() == std::char_traits<char>::eof()) return text;
    }
  }
  in.clear();  // not seekable (a pipe): read it as a stream
  in.seekg(0, std::ios::beg);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<Fact> loadFactFile(const std::string& path) {
  return parseFacts(readTextFile(path, "loadFactFile"), path);
}

}  // namespace relact::internal
