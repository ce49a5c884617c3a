#pragma once
// The bridge between a kernel's relational state and a DDS topic of facts (docs/sharing.md).
// Local facts that match `publish` are written as instances keyed by (origin, tuple); facts of
// other kernels that match `subscribe` are handed to the kernel, which applies them at its tick
// boundary. Everything but originOf() runs on the kernel thread.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "relational/Fact.h"
#include "share/FactFilter.h"
#include "share/ShareSettings.h"

namespace relact::internal {

class CycloneDomain;
struct FactSample;

class FactBridge {
 public:
  using Report = std::function<void(const std::string& message)>;
  // Cyclone's handles by their underlying types (checked in FactBridge.cpp), so that the kernel
  // holding a bridge compiles without Cyclone's headers: Cyclone stays in kernel/share.
  using Entity = std::int32_t;           ///< dds_entity_t
  using InstanceHandle = std::uint64_t;  ///< dds_instance_handle_t
  /// Joins the domain. Throws std::runtime_error when Cyclone refuses (bad CYCLONEDDS_URI, a
  /// domain id out of range). `warn` receives problems found later (a second kernel of the
  /// same name, a fact that does not parse).
  FactBridge(ShareSettings settings, Report warn);
  ~FactBridge();
  FactBridge(const FactBridge&) = delete;
  FactBridge& operator=(const FactBridge&) = delete;

  /// A change of the local state: written when it matches `publish` and the fact is this
  /// kernel's own (a fact another kernel shared is never sent back).
  void localAdd(const Fact& fact);
  /// False when no `publish` pattern can match a fact with this predicate (so that the kernel
  /// does not build every changed fact of a busy rule set).
  bool mayPublish(const std::string& predicate) const;
  void localRemove(const Fact& fact);
  /// Sends what this tick wrote, when Cyclone batches writes (Internal/WriteBatch).
  void flush();
  /// What arrived since the last call, as facts to apply (removals negated), in arrival order.
  std::vector<Fact> receive();
  /// The name of the kernel a shared fact came from, "" for a fact of this kernel. Any thread.
  std::string originOf(const std::string& tuple) const;
  const ShareSettings& settings() const { return settings_; }

 private:
  struct Instance {
    std::string origin;
    std::string tuple;
  };
  /// Who holds a shared tuple and with which text, in order of arrival.
  struct Holders {
    std::vector<std::pair<std::string, std::string>> byOrigin;  // origin, text
  };

  void createEntities();
  void arrived(const FactSample& sample, InstanceHandle instance, std::vector<Fact>& out);
  void gone(InstanceHandle instance, std::vector<Fact>& out);
  void parseInto(const std::string& text, std::vector<Fact>& out);

  ShareSettings settings_;
  Report warn_;
  FactFilter publish_;
  FactFilter subscribe_;
  std::shared_ptr<CycloneDomain> domain_;
  Entity participant_ = 0;
  Entity topic_ = 0;
  Entity writer_ = 0;
  Entity reader_ = 0;
  std::set<std::string> written_;  ///< tuples this kernel has written and not removed
  std::map<InstanceHandle, Instance> instances_;
  std::map<std::string, Holders> held_;  ///< tuple → the kernels that share it
  bool nameClashReported_ = false;
  mutable std::mutex originMutex_;
  std::map<std::string, std::string> origins_;  ///< tuple → origin, for originOf
};

}  // namespace relact::internal
