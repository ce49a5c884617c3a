#pragma once
// Reads an MCAP file written by McapWriter (or any uncompressed MCAP): schemas, channels,
// messages in log-time order, attachments. A file cut short (a killed run) is read up to its
// last complete record, and truncated() says so.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace relact::internal {

struct McapChannel {
  std::uint16_t id = 0;
  std::string topic, messageEncoding, schemaName;
};

struct McapMessage {
  std::uint16_t channel = 0;
  std::uint64_t logTimeNs = 0;
  std::string data;
};

struct McapAttachment {
  std::string name, mediaType, data;
};

class McapReader {
 public:
  /// Reads the whole file. Throws InputError when it is missing, not MCAP, or uses a compression
  /// this build cannot read.
  explicit McapReader(const std::string& path);

  const std::map<std::uint16_t, McapChannel>& channels() const { return channels_; }
  /// Every message, sorted by log time (stable: same-time messages keep their file order).
  const std::vector<McapMessage>& messages() const { return messages_; }
  const std::vector<McapAttachment>& attachments() const { return attachments_; }
  /// The topic of a message's channel ("" when the channel is unknown).
  const std::string& topic(const McapMessage& m) const;
  /// True when the file ends before its footer (the writer did not close it).
  bool truncated() const { return truncated_; }
  const std::string& path() const { return path_; }

 private:
  void readRecords(const std::string& bytes, std::size_t begin, std::size_t end, bool inChunk);

  std::string path_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::map<std::uint16_t, std::string> schemaNames_;
  std::vector<McapMessage> messages_;
  std::vector<McapAttachment> attachments_;
  bool truncated_ = true;
};

}  // namespace relact::internal
