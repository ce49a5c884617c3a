#pragma once
// One Cyclone DDS domain per process and domain id, shared by the kernels of the process (a test
// or a script may open several). Created with the user's CYCLONEDDS_URI plus the lease the share
// section asks for; deleted with the last kernel that uses it.
#include <dds/dds.h>

#include <memory>
#include <string>

namespace relact::internal {

class CycloneDomain {
 public:
  /// Throws std::runtime_error when Cyclone refuses the configuration.
  static std::shared_ptr<CycloneDomain> acquire(int domainId, double leaseSeconds);
  ~CycloneDomain();
  CycloneDomain(const CycloneDomain&) = delete;
  CycloneDomain& operator=(const CycloneDomain&) = delete;

  int id() const { return id_; }

 private:
  CycloneDomain(int id, dds_entity_t handle) : id_(id), handle_(handle) {}
  int id_;
  dds_entity_t handle_;
};

/// The configuration handed to dds_create_domain: CYCLONEDDS_URI's (files or XML), then ours.
std::string cycloneConfiguration(double leaseSeconds);

/// "dds_create_participant: Bad parameter" for a Cyclone return code.
std::string ddsError(const char* call, dds_return_t code);

}  // namespace relact::internal
