#pragma once
// Cyclone DDS on the loopback interface only, for tests: unicast discovery to 127.0.0.1, no
// multicast, and a partition of its own per test process so that parallel tests never meet.
#include <string>

namespace relact::test {

/// A folder under the temporary directory for this test process, removed when it exits.
std::string temporaryFolder(const std::string& name);

/// The loopback configuration of docs/sharing.md (its xml block after the loopback mark).
std::string loopbackConfiguration();

/// Writes the configuration file and sets CYCLONEDDS_URI and RELACT_SHARE_PARTITION for this
/// process and the children it starts. Idempotent; returns the partition.
const std::string& useLoopbackCyclone();

}  // namespace relact::test
