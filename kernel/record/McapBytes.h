#pragma once
// Little-endian encoding of MCAP's primitive fields (integers, length-prefixed strings and maps).
#include <cstdint>
#include <map>
#include <string>

namespace relact::internal::mcap {

template <typename T>
void put(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xff));
}

inline void putString(std::string& out, const std::string& s) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

inline void putStringMap(std::string& out, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    putString(body, k);
    putString(body, v);
  }
  putString(out, body);  // a map is its byte length, then the entries
}

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;

enum Opcode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  DataEnd = 0x0F,
  Statistics = 0x0B,
};

}  // namespace relact::internal::mcap
