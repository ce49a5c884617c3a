#pragma once
// What `relact view` serves: a recording's messages as JSON events, its attachments, and (live)
// the messages still to come. Thread-safe.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "record/McapReader.h"

namespace relact::internal {

class RecordingFeed {
 public:
  /// Every message of a finished (or cut-short) recording.
  void load(const McapReader& reader);
  void add(const std::string& topic, std::uint64_t ns, const std::string& json);
  void addAttachment(const std::string& name, const std::string& data);
  void finish();
  /// {"live", "done", "source", "attachments": [names], "messages": [events]}
  std::string snapshot(bool live, const std::string& source) const;
  /// Waits up to `seconds` for messages past `from` (or the end); returns them.
  std::vector<std::string> waitFrom(std::size_t from, double seconds, bool* done) const;
  bool attachment(const std::string& name, std::string* data) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<std::string> events_;  ///< {"topic", "t", "data"} each
  std::map<std::string, std::string> attachments_;
  bool done_ = false;
};

}  // namespace relact::internal
