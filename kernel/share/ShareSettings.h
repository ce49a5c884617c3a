#pragma once
// A scenario's `share` section (docs/sharing.md): which facts this kernel publishes to other
// kernels and which it takes from them, over a DDS domain.
#include <string>
#include <vector>

#include "relational/Fact.h"

namespace relact::internal {

struct ShareSettings {
  int domain = 0;                ///< the DDS domain id (0..232)
  std::string name;              ///< this kernel's origin name; unique among the kernels
  std::vector<Fact> publish;     ///< patterns of the facts sent to the others
  std::vector<Fact> subscribe;   ///< patterns of the facts taken from the others
  std::string partition;         ///< DDS partition; kernels meet only within one
  double lease = 10.0;           ///< seconds after which a silent kernel's facts are removed
};

/// RELACT_SHARE_DOMAIN and RELACT_SHARE_PARTITION, when set, override the scenario's values (as
/// ROS_DOMAIN_ID does for ROS 2), so that parallel runs of the same scenarios never meet. Throws
/// std::runtime_error for a RELACT_SHARE_DOMAIN that is not a domain id.
ShareSettings withEnvironmentOverrides(ShareSettings settings);

}  // namespace relact::internal
