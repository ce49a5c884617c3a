#include "share/CycloneDomain.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

namespace relact::internal {
namespace {

std::mutex g_mutex;
std::map<int, std::weak_ptr<CycloneDomain>> g_domains;

}  // namespace

std::string ddsError(const char* call, dds_return_t code) {
  return std::string(call) + ": " + dds_strretcode(code);
}

std::string cycloneConfiguration(double leaseSeconds) {
  long ms = std::lround(leaseSeconds * 1000.0);
  std::string ours = "<CycloneDDS><Domain Id=\"any\"><Discovery><LeaseDuration>" +
                     std::to_string(ms) + "ms</LeaseDuration></Discovery></Domain></CycloneDDS>";
  const char* user = std::getenv("CYCLONEDDS_URI");
  // Later parts override earlier ones, so the share section's lease wins over the user's file.
  return user && *user ? std::string(user) + "," + ours : ours;
}

std::shared_ptr<CycloneDomain> CycloneDomain::acquire(int domainId, double leaseSeconds) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (auto existing = g_domains[domainId].lock()) return existing;
  std::string config = cycloneConfiguration(leaseSeconds);
  dds_entity_t handle = dds_create_domain(static_cast<dds_domainid_t>(domainId), config.c_str());
  // Another part of the process (a DDS library of the user's, or a domain of ours still being
  // deleted) has the domain already: use it as it is configured.
  if (handle == DDS_RETCODE_PRECONDITION_NOT_MET) handle = 0;
  if (handle < 0)
    throw std::runtime_error(ddsError("dds_create_domain", handle) + " (domain " +
                             std::to_string(domainId) + ", CYCLONEDDS_URI and lease " +
                             std::to_string(leaseSeconds) + " s)");
  std::shared_ptr<CycloneDomain> domain(new CycloneDomain(domainId, handle));
  g_domains[domainId] = domain;
  return domain;
}

CycloneDomain::~CycloneDomain() {
  if (handle_ > 0) dds_delete(handle_);
}

}  // namespace relact::internal
