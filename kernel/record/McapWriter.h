#pragma once
// Writes an MCAP file (mcap.dev, format version 0): schemas and channels at the top of the data
// section, messages in uncompressed chunks that are flushed to disk as they close, each chunk
// followed by its message indexes, and on close() the summary (schemas, channels, chunk indexes,
// statistics) and the footer. A process killed mid-run leaves a file readable up to its last
// complete chunk.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace relact::internal {

class McapWriter {
 public:
  /// Opens (truncates) `path` and writes the magic and the header. Throws InputError when the
  /// file cannot be opened.
  explicit McapWriter(const std::string& path, const std::string& profile = "");
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema record (encoding e.g. "jsonschema"); returns its id (1, 2, ...).
  std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  /// A channel record; returns its id (0, 1, ...).
  std::uint16_t addChannel(const std::string& topic, std::uint16_t schemaId,
                           const std::string& messageEncoding,
                           const std::map<std::string, std::string>& metadata = {});
  /// An attachment (e.g. a mesh file), written outside the chunks.
  void addAttachment(const std::string& name, const std::string& mediaType,
                     const std::string& data, std::uint64_t logTimeNs);
  /// Appends a message to the open chunk.
  void write(std::uint16_t channelId, std::uint64_t logTimeNs, const std::string& data);
  /// Bytes in the open chunk.
  std::size_t chunkBytes() const { return chunk_.size(); }
  /// Writes the open chunk and its message indexes, and flushes the file.
  void flushChunk();
  /// Flushes what was written outside chunks (header, schemas, channels, attachments).
  void flush();
  /// Flushes the last chunk and writes the data end, the summary and the footer. Idempotent.
  void close();
  const std::string& path() const { return path_; }

 private:
  struct ChunkIndex {
    std::uint64_t start = 0, end = 0, offset = 0, length = 0, uncompressed = 0;
    std::map<std::uint16_t, std::uint64_t> indexOffsets;
    std::uint64_t indexLength = 0;
  };
  void writeRecord(std::uint8_t opcode, const std::string& body);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;  ///< bytes written so far
  std::uint32_t dataCrc_ = 0;
  std::vector<std::string> schemaRecords_, channelRecords_;
  std::string chunk_;
  std::uint64_t chunkStart_ = UINT64_MAX, chunkEnd_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunkIndex_;
  std::vector<ChunkIndex> chunkIndexes_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::map<std::uint16_t, std::uint64_t> channelMessageCounts_;
  std::uint64_t messageCount_ = 0, attachmentCount_ = 0;
  std::uint64_t firstTime_ = UINT64_MAX, lastTime_ = 0;
};

/// CRC-32 (ISO-HDLC, as MCAP uses), continuing from `crc`.
std::uint32_t crc32Update(std::uint32_t crc, const void* data, std::size_t size);

}  // namespace relact::internal
