#include "record/McapWriter.h"

#include <array>

#include "common/InputError.h"
#include "record/McapBytes.h"

namespace relact::internal {

using mcap::put;
using mcap::putString;

namespace {

std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

void putRecord(std::string& out, std::uint8_t opcode, const std::string& body) {
  out.push_back(static_cast<char>(opcode));
  put<std::uint64_t>(out, body.size());
  out += body;
}

}  // namespace

std::uint32_t crc32Update(std::uint32_t crc, const void* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = makeCrcTable();
  const auto* bytes = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ bytes[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(const std::string& path, const std::string& profile) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw InputError(path, 0, 0, "McapWriter: cannot open the recording for writing");
  std::fwrite(mcap::kMagic, 1, mcap::kMagicSize, file_);
  offset_ = mcap::kMagicSize;
  std::string header;
  putString(header, profile);
  putString(header, "relact");
  writeRecord(mcap::Header, header);
}

McapWriter::~McapWriter() {
  close();
}

void McapWriter::writeRecord(std::uint8_t opcode, const std::string& body) {
  std::string record;
  putRecord(record, opcode, body);
  std::fwrite(record.data(), 1, record.size(), file_);
  offset_ += record.size();
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
  auto id = static_cast<std::uint16_t>(schemaRecords_.size() + 1);  // 0 means "no schema"
  std::string body;
  put<std::uint16_t>(body, id);
  putString(body, name);
  putString(body, encoding);
  putString(body, data);
  writeRecord(mcap::Schema, body);
  schemaRecords_.push_back(body);
  return id;
}

std::uint16_t McapWriter::addChannel(const std::string& topic, std::uint16_t schemaId,
                                     const std::string& messageEncoding,
                                     const std::map<std::string, std::string>& metadata) {
  auto id = static_cast<std::uint16_t>(channelRecords_.size());
  std::string body;
  put<std::uint16_t>(body, id);
  put<std::uint16_t>(body, schemaId);
  putString(body, topic);
  putString(body, messageEncoding);
  mcap::putStringMap(body, metadata);
  writeRecord(mcap::Channel, body);
  channelRecords_.push_back(body);
  channelMessageCounts_[id] = 0;
  return id;
}

void McapWriter::addAttachment(const std::string& name, const std::string& mediaType,
                               const std::string& data, std::uint64_t logTimeNs) {
  std::string body;
  put<std::uint64_t>(body, logTimeNs);
  put<std::uint64_t>(body, logTimeNs);
  putString(body, name);
  putString(body, mediaType);
  put<std::uint64_t>(body, data.size());
  body += data;
  put<std::uint32_t>(body, crc32Update(0, body.data(), body.size()));
  writeRecord(mcap::Attachment, body);
  ++attachmentCount_;
}

void McapWriter::write(std::uint16_t channelId, std::uint64_t logTimeNs, const std::string& data) {
  chunkIndex_[channelId].emplace_back(logTimeNs, chunk_.size());
  chunk_.push_back(static_cast<char>(mcap::Message));
  put<std::uint64_t>(chunk_, 2 + 4 + 8 + 8 + data.size());
  put<std::uint16_t>(chunk_, channelId);
  put<std::uint32_t>(chunk_, sequence_[channelId]++);
  put<std::uint64_t>(chunk_, logTimeNs);
  put<std::uint64_t>(chunk_, logTimeNs);
  chunk_ += data;
  chunkStart_ = std::min(chunkStart_, logTimeNs);
  chunkEnd_ = std::max(chunkEnd_, logTimeNs);
  ++channelMessageCounts_[channelId];
  ++messageCount_;
  firstTime_ = std::min(firstTime_, logTimeNs);
  lastTime_ = std::max(lastTime_, logTimeNs);
}

void McapWriter::flushChunk() {
  if (!file_ || chunk_.empty()) return;
  ChunkIndex index;
  index.start = chunkStart_;
  index.end = chunkEnd_;
  index.offset = offset_;
  index.uncompressed = chunk_.size();
  std::string body;
  put<std::uint64_t>(body, chunkStart_);
  put<std::uint64_t>(body, chunkEnd_);
  put<std::uint64_t>(body, chunk_.size());
  put<std::uint32_t>(body, crc32Update(0, chunk_.data(), chunk_.size()));
  putString(body, "");  // no compression
  put<std::uint64_t>(body, chunk_.size());
  body += chunk_;
  writeRecord(mcap::Chunk, body);
  index.length = offset_ - index.offset;
  std::uint64_t indexStart = offset_;
  for (const auto& [channel, entries] : chunkIndex_) {
    std::string idx;
    put<std::uint16_t>(idx, channel);
    put<std::uint32_t>(idx, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      put<std::uint64_t>(idx, time);
      put<std::uint64_t>(idx, offset);
    }
    index.indexOffsets[channel] = offset_;
    writeRecord(mcap::MessageIndex, idx);
  }
  index.indexLength = offset_ - indexStart;
  chunkIndexes_.push_back(index);
  chunk_.clear();
  chunkIndex_.clear();
  chunkStart_ = UINT64_MAX;
  chunkEnd_ = 0;
  std::fflush(file_);
}

void McapWriter::flush() {
  if (file_) std::fflush(file_);
}

void McapWriter::close() {
  if (!file_) return;
  flushChunk();
  std::string dataEnd;
  put<std::uint32_t>(dataEnd, 0);  // 0: the data section's CRC is not computed
  writeRecord(mcap::DataEnd, dataEnd);
  std::uint64_t summaryStart = offset_;
  for (const std::string& s : schemaRecords_) writeRecord(mcap::Schema, s);
  for (const std::string& c : channelRecords_) writeRecord(mcap::Channel, c);
  for (const ChunkIndex& c : chunkIndexes_) {
    std::string body;
    put<std::uint64_t>(body, c.start);
    put<std::uint64_t>(body, c.end);
    put<std::uint64_t>(body, c.offset);
    put<std::uint64_t>(body, c.length);
    std::string offsets;
    for (const auto& [channel, at] : c.indexOffsets) {
      put<std::uint16_t>(offsets, channel);
      put<std::uint64_t>(offsets, at);
    }
    putString(body, offsets);
    put<std::uint64_t>(body, c.indexLength);
    putString(body, "");
    put<std::uint64_t>(body, c.uncompressed);
    put<std::uint64_t>(body, c.uncompressed);
    writeRecord(mcap::ChunkIndex, body);
  }
  std::string stats;
  put<std::uint64_t>(stats, messageCount_);
  put<std::uint16_t>(stats, static_cast<std::uint16_t>(schemaRecords_.size()));
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(channelRecords_.size()));
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(attachmentCount_));
  put<std::uint32_t>(stats, 0);  // metadata records
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(chunkIndexes_.size()));
  put<std::uint64_t>(stats, messageCount_ ? firstTime_ : 0);
  put<std::uint64_t>(stats, lastTime_);
  std::string counts;
  for (const auto& [channel, n] : channelMessageCounts_) {
    put<std::uint16_t>(counts, channel);
    put<std::uint64_t>(counts, n);
  }
  putString(stats, counts);
  writeRecord(mcap::Statistics, stats);
  std::string footer;
  put<std::uint64_t>(footer, summaryStart);
  put<std::uint64_t>(footer, 0);  // no summary offset section
  put<std::uint32_t>(footer, 0);  // summary CRC not computed
  writeRecord(mcap::Footer, footer);
  std::fwrite(mcap::kMagic, 1, mcap::kMagicSize, file_);
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace relact::internal
