#include "relational/Fact.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace relact::internal {

namespace {

constexpr std::string_view kNonSymbolChars = "(){}[]=,!\"'";

std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

struct ValuePrinter {
  std::string operator()(double number) const { return formatNumber(number); }
  std::string operator()(const std::vector<double>& numbers) const {
    std::string out = "[";
    for (std::size_t i = 0; i < numbers.size(); ++i) {
      if (i > 0) out += ", ";
      out += formatNumber(numbers[i]);
    }
    return out + "]";
  }
  std::string operator()(const std::string& text) const { return quote(text); }
  std::string operator()(bool flag) const { return flag ? "true" : "false"; }
};

}  // namespace

std::string Fact::tupleString() const {
  std::string out = "(";
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    if (i > 0) out += ' ';
    out += symbols[i];
  }
  return out + ")";
}

bool operator==(const Fact& a, const Fact& b) {
  // A NaN value compares by its bits being NaN, so that a fact equals its own round trip.
  bool sameValue =
      a.value.has_value() == b.value.has_value() &&
      (!a.value || *a.value == *b.value || (std::isnan(*a.value) && std::isnan(*b.value)));
  return a.negated == b.negated && sameValue && a.symbols == b.symbols && a.params == b.params;
}

std::string formatNumber(double number) {
  if (std::isnan(number)) return "nan";
  if (std::isinf(number)) return number > 0 ? "inf" : "-inf";
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
  return std::string(buffer, result.ptr);
}

std::string toString(const relact::ParamValue& value) {
  return std::visit(ValuePrinter{}, value);
}

std::string toString(const Fact& fact) {
  std::string out = fact.tupleString();
  if (!fact.params.empty()) {
    out += "{";
    for (const auto& [key, value] : fact.params.values()) {
      out += ' ';
      out += key;
      out += '=';
      out += toString(value);
    }
    out += " }";
  }
  if (fact.value) out += "=" + formatNumber(*fact.value);
  if (fact.negated) out += '!';
  return out;
}

bool isSymbol(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) ||
        kNonSymbolChars.find(c) != std::string_view::npos)
      return false;
  }
  return true;
}

}  // namespace relact::internal
