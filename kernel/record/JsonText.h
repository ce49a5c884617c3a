#pragma once
// Appending JSON text by hand: the recorder writes a message per tick and must stay cheap.
#include <charconv>
#include <cstdio>
#include <string>

namespace relact::internal::json {

inline void appendString(std::string& out, const std::string& s) {
  out.push_back('"');
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
          out += buf;
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

/// The shortest text that reads back as the same double; JSON has no NaN or infinity: null.
inline void appendNumber(std::string& out, double v) {
  if (v != v || v - v != 0) {
    out += "null";
    return;
  }
  char buf[32];
  auto result = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, result.ptr);
}

template <typename Vector>
void appendArray(std::string& out, const Vector& v) {
  out.push_back('[');
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (i) out.push_back(',');
    appendNumber(out, v[i]);
  }
  out.push_back(']');
}

}  // namespace relact::internal::json
