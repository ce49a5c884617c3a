#include "share/FactBridge.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <type_traits>

#include "common/InputError.h"
#include "relational/FactParser.h"
#include "share/CycloneDomain.h"
#include "share/FactSample.h"

namespace relact::internal {
namespace {

constexpr const char* kTopicName = "relact_facts";
constexpr int kTakeBatch = 64;
static_assert(std::is_same_v<FactBridge::Entity, dds_entity_t>);
static_assert(std::is_same_v<FactBridge::InstanceHandle, dds_instance_handle_t>);

dds_entity_t checked(dds_entity_t entity, const char* call) {
  if (entity < 0) throw std::runtime_error("share: " + ddsError(call, entity));
  return entity;
}

dds_duration_t nanoseconds(double seconds) {
  return static_cast<dds_duration_t>(std::llround(seconds * 1e9));
}

dds_qos_t* sharedQos(const ShareSettings& settings) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  // Late joiners get the facts that hold now: the writer keeps the newest sample per instance.
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, nanoseconds(settings.lease));
  if (!settings.partition.empty()) {
    const char* partitions[] = {settings.partition.c_str()};
    dds_qset_partition(qos, 1, partitions);
  }
  return qos;
}

}  // namespace

ShareSettings withEnvironmentOverrides(ShareSettings settings) {
  if (const char* domain = std::getenv("RELACT_SHARE_DOMAIN"); domain && *domain) {
    char* end = nullptr;
    long id = std::strtol(domain, &end, 10);
    if (*end != '\0' || id < 0 || id > 232)
      throw std::runtime_error("share: RELACT_SHARE_DOMAIN='" + std::string(domain) +
                               "' is not a domain id (0..232)");
    settings.domain = static_cast<int>(id);
  }
  if (const char* partition = std::getenv("RELACT_SHARE_PARTITION"); partition && *partition)
    settings.partition = partition;
  return settings;
}

FactBridge::FactBridge(ShareSettings settings, Report warn)
    : settings_(withEnvironmentOverrides(std::move(settings))),  // throws on a bad override
      warn_(std::move(warn)),
      publish_(settings_.publish),
      subscribe_(settings_.subscribe) {
  if (settings_.domain < 0 || settings_.domain > 232)
    throw std::runtime_error("share: domain " + std::to_string(settings_.domain) +
                             " is out of range (0..232)");
  domain_ = CycloneDomain::acquire(settings_.domain, settings_.lease);
  try {
    createEntities();
  } catch (...) {
    if (participant_ > 0) dds_delete(participant_);
    throw;
  }
}

FactBridge::~FactBridge() {
  // Deleting the participant unregisters every instance it wrote: the other kernels remove
  // this kernel's facts at once instead of after the lease.
  if (participant_ > 0) dds_delete(participant_);
}

void FactBridge::createEntities() {
  participant_ = checked(
      dds_create_participant(static_cast<dds_domainid_t>(settings_.domain), nullptr, nullptr),
      "dds_create_participant");
  topic_ = checked(
      dds_create_topic(participant_, &kFactSampleDescriptor, kTopicName, nullptr, nullptr),
      "dds_create_topic");
  dds_qos_t* qos = sharedQos(settings_);
  dds_entity_t publisher = dds_create_publisher(participant_, qos, nullptr);
  dds_entity_t subscriber = dds_create_subscriber(participant_, qos, nullptr);
  if (!publish_.empty() && publisher > 0)
    writer_ = dds_create_writer(publisher, topic_, qos, nullptr);
  if (!subscribe_.empty() && subscriber > 0) {
    // Two kernels in one process (a test, a script) still exchange facts; only this kernel's
    // own writer is ignored.
    dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
    reader_ = dds_create_reader(subscriber, topic_, qos, nullptr);
  }
  dds_delete_qos(qos);
  checked(publisher, "dds_create_publisher");
  checked(subscriber, "dds_create_subscriber");
  if (!publish_.empty()) checked(writer_, "dds_create_writer");
  if (!subscribe_.empty()) checked(reader_, "dds_create_reader");
}

void FactBridge::localAdd(const Fact& fact) {
  if (writer_ <= 0 || !publish_.matches(fact)) return;
  std::string tuple = fact.tupleString();
  if (held_.count(tuple)) return;  // another kernel's fact: never echoed back
  std::string text = toString(fact);
  FactSample sample{const_cast<char*>(settings_.name.c_str()), tuple.data(), text.data()};
  dds_return_t rc = dds_write(writer_, &sample);
  if (rc < 0) {
    warn_("share: " + ddsError("dds_write", rc) + " for " + text);
    return;
  }
  written_.insert(tuple);
}

bool FactBridge::mayPublish(const std::string& predicate) const {
  return writer_ > 0 && publish_.mayMatch(predicate);
}

void FactBridge::localRemove(const Fact& fact) {
  if (writer_ <= 0) return;
  std::string tuple = fact.tupleString();
  auto it = written_.find(tuple);
  if (it == written_.end()) return;
  written_.erase(it);
  std::string empty;
  FactSample key{const_cast<char*>(settings_.name.c_str()), tuple.data(), empty.data()};
  // Unregistering disposes the instance (autodispose_unregistered_instances, the default) and
  // lets the writer forget it, so that a late joiner is not told about removed facts.
  dds_return_t rc = dds_unregister_instance(writer_, &key);
  if (rc < 0) warn_("share: " + ddsError("dds_unregister_instance", rc) + " for " + tuple);
}

void FactBridge::flush() {
  if (writer_ > 0) dds_write_flush(writer_);
}

std::vector<Fact> FactBridge::receive() {
  std::vector<Fact> out;
  if (reader_ <= 0) return out;
  while (true) {
    void* samples[kTakeBatch] = {nullptr};
    dds_sample_info_t infos[kTakeBatch];
    dds_return_t n = dds_take(reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      const dds_sample_info_t& info = infos[i];
      // A fact that came and went before this tick is applied and removed: rules and goals
      // still see it (the instance state is the instance's now, not the sample's).
      if (info.valid_data)
        arrived(*static_cast<const FactSample*>(samples[i]), info.instance_handle, out);
      if (info.instance_state != DDS_IST_ALIVE) gone(info.instance_handle, out);
    }
    dds_return_loan(reader_, samples, n);
    if (n < kTakeBatch) break;
  }
  return out;
}

void FactBridge::arrived(const FactSample& sample, InstanceHandle instance,
                         std::vector<Fact>& out) {
  std::string origin = sample.origin ? sample.origin : "";
  if (origin == settings_.name) {
    if (!nameClashReported_)
      warn_("share: another kernel on domain " + std::to_string(settings_.domain) +
            " is also named '" + origin + "'; its facts are ignored (give each kernel its own "
            "share.name)");
    nameClashReported_ = true;
    return;
  }
  std::string tuple = sample.tuple ? sample.tuple : "";
  std::string text = sample.text ? sample.text : "";
  Fact fact;
  try {
    fact = parseFact(text, "share");
  } catch (const InputError& e) {
    warn_("share: a fact from '" + origin + "' does not parse: " + e.message());
    return;
  }
  if (!subscribe_.matches(fact)) return;
  instances_[instance] = {origin, tuple};
  auto& holders = held_[tuple].byOrigin;
  holders.erase(std::remove_if(holders.begin(), holders.end(),
                               [&](const auto& h) { return h.first == origin; }),
                holders.end());
  holders.emplace_back(origin, text);
  {
    std::lock_guard<std::mutex> lock(originMutex_);
    origins_[tuple] = origin;
  }
  out.push_back(std::move(fact));
}

void FactBridge::gone(InstanceHandle instance, std::vector<Fact>& out) {
  auto it = instances_.find(instance);
  if (it == instances_.end()) return;  // a fact this kernel never took (not subscribed)
  Instance gone = it->second;
  instances_.erase(it);
  auto held = held_.find(gone.tuple);
  if (held == held_.end()) return;
  auto& holders = held->second.byOrigin;
  holders.erase(std::remove_if(holders.begin(), holders.end(),
                               [&](const auto& h) { return h.first == gone.origin; }),
                holders.end());
  std::lock_guard<std::mutex> lock(originMutex_);
  if (holders.empty()) {
    held_.erase(held);
    origins_.erase(gone.tuple);
    Fact removal = parseFact(gone.tuple, "share");
    removal.negated = true;
    out.push_back(std::move(removal));
    return;
  }
  // Another kernel still shares the fact: it stays, with that kernel's parameters.
  origins_[gone.tuple] = holders.back().first;
  out.push_back(parseFact(holders.back().second, "share"));
}

std::string FactBridge::originOf(const std::string& tuple) const {
  std::lock_guard<std::mutex> lock(originMutex_);
  auto it = origins_.find(tuple);
  return it == origins_.end() ? "" : it->second;
}

}  // namespace relact::internal
