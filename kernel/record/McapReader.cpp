#include "record/McapReader.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/InputError.h"
#include "record/McapBytes.h"

namespace relact::internal {

namespace {

/// Reads fields of one record; throws std::out_of_range past its end.
class FieldReader {
 public:
  FieldReader(const std::string& bytes, std::size_t begin, std::size_t end)
      : bytes_(bytes), at_(begin), end_(end) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    at_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string string() { return bytes(get<std::uint32_t>()); }
  std::string bytes(std::uint64_t n) {
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::string rest() { return bytes(end_ - at_); }
  std::size_t at() const { return at_; }

 private:
  void need(std::uint64_t n) const {
    if (n > end_ - at_) throw std::out_of_range("field past the record's end");
  }
  const std::string& bytes_;
  std::size_t at_, end_;
};

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "McapReader: cannot open the recording");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  if (bytes.size() < mcap::kMagicSize || bytes.compare(0, mcap::kMagicSize, mcap::kMagic, mcap::kMagicSize) != 0)
    throw InputError(path, 0, 0, "McapReader: not an MCAP file (the magic bytes are missing)");
  readRecords(bytes, mcap::kMagicSize, bytes.size(), false);
  std::stable_sort(messages_.begin(), messages_.end(),
                   [](const McapMessage& a, const McapMessage& b) { return a.logTimeNs < b.logTimeNs; });
}

const std::string& McapReader::topic(const McapMessage& m) const {
  static const std::string none;
  auto it = channels_.find(m.channel);
  return it == channels_.end() ? none : it->second.topic;
}

void McapReader::readRecords(const std::string& bytes, std::size_t begin, std::size_t end,
                             bool inChunk) {
  std::size_t at = begin;
  while (end - at >= 9) {
    auto opcode = static_cast<std::uint8_t>(bytes[at]);
    FieldReader head(bytes, at + 1, end);
    auto length = head.get<std::uint64_t>();
    std::size_t bodyStart = at + 9;
    if (length > end - bodyStart) return;  // cut short: keep what came before
    std::size_t bodyEnd = bodyStart + length;
    FieldReader r(bytes, bodyStart, bodyEnd);
    try {
      switch (opcode) {
        case mcap::Schema: {
          auto id = r.get<std::uint16_t>();
          schemaNames_[id] = r.string();
          break;
        }
        case mcap::Channel: {
          McapChannel c;
          c.id = r.get<std::uint16_t>();
          auto schema = r.get<std::uint16_t>();
          c.topic = r.string();
          c.messageEncoding = r.string();
          c.schemaName = schemaNames_.count(schema) ? schemaNames_[schema] : "";
          channels_[c.id] = c;
          break;
        }
        case mcap::Message: {
          McapMessage m;
          m.channel = r.get<std::uint16_t>();
          r.get<std::uint32_t>();  // sequence
          m.logTimeNs = r.get<std::uint64_t>();
          r.get<std::uint64_t>();  // publish time
          m.data = r.rest();
          messages_.push_back(std::move(m));
          break;
        }
        case mcap::Chunk: {
          if (inChunk) break;
          r.get<std::uint64_t>();
          r.get<std::uint64_t>();
          r.get<std::uint64_t>();
          r.get<std::uint32_t>();
          std::string compression = r.string();
          if (!compression.empty())
            throw InputError(path_, 0, 0,
                             "McapReader: chunk compression '" + compression +
                                 "' is not supported (relact writes uncompressed chunks)");
          auto size = r.get<std::uint64_t>();
          if (size > bodyEnd - r.at()) return;
          readRecords(bytes, r.at(), r.at() + size, true);
          break;
        }
        case mcap::Attachment: {
          McapAttachment a;
          r.get<std::uint64_t>();
          r.get<std::uint64_t>();
          a.name = r.string();
          a.mediaType = r.string();
          a.data = r.bytes(r.get<std::uint64_t>());
          attachments_.push_back(std::move(a));
          break;
        }
        case mcap::DataEnd:
          truncated_ = false;
          return;  // the summary repeats what the data section had
        default:
          break;  // indexes, statistics, records of newer versions
      }
    } catch (const std::out_of_range&) {
      throw InputError(path_, 0, 0,
                       "McapReader: record at byte " + std::to_string(at) + " is malformed");
    }
    at = bodyEnd;
  }
}

}  // namespace relact::internal
