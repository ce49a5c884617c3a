#include "cli/RecordingFeed.h"

#include <chrono>

#include "record/JsonText.h"

namespace relact::internal {

void RecordingFeed::load(const McapReader& reader) {
  for (const McapAttachment& a : reader.attachments()) addAttachment(a.name, a.data);
  for (const McapMessage& m : reader.messages()) add(reader.topic(m), m.logTimeNs, m.data);
  finish();
}

void RecordingFeed::add(const std::string& topic, std::uint64_t ns, const std::string& data) {
  std::string event = "{\"topic\":";
  json::appendString(event, topic);
  event += ",\"t\":";
  json::appendNumber(event, static_cast<double>(ns) * 1e-9);
  event += ",\"data\":" + data + "}";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(event));
  }
  changed_.notify_all();
}

void RecordingFeed::addAttachment(const std::string& name, const std::string& data) {
  std::lock_guard<std::mutex> lock(mutex_);
  attachments_[name] = data;
}

void RecordingFeed::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
}

std::string RecordingFeed::snapshot(bool live, const std::string& source) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out = live ? "{\"live\":true" : "{\"live\":false";
  out += done_ ? ",\"done\":true,\"source\":" : ",\"done\":false,\"source\":";
  json::appendString(out, source);
  out += ",\"attachments\":[";
  bool first = true;
  for (const auto& [name, data] : attachments_) {
    if (!first) out.push_back(',');
    first = false;
    json::appendString(out, name);
  }
  out += "],\"messages\":[";
  for (std::size_t i = 0; i < events_.size(); ++i) {
    if (i) out.push_back(',');
    out += events_[i];
  }
  out += "]}";
  return out;
}

std::vector<std::string> RecordingFeed::waitFrom(std::size_t from, double seconds,
                                                 bool* done) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(seconds),
                    [&] { return done_ || events_.size() > from; });
  *done = done_;
  if (from >= events_.size()) return {};
  return {events_.begin() + static_cast<std::ptrdiff_t>(from), events_.end()};
}

bool RecordingFeed::attachment(const std::string& name, std::string* data) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = attachments_.find(name);
  if (it == attachments_.end()) return false;
  *data = it->second;
  return true;
}

}  // namespace relact::internal
