#pragma once
// The trajectory file KOMO writes and runTrajectory reads (docs/trajectory-format.md).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace relact::komo {

/// Writes `# relact trajectory v1`, `# joints: ...`, then `t q1 .. qn` per column of
/// trajectory (n x (T+1)), t = column * dt, with %.17g. Throws std::runtime_error on I/O errors.
void writeTrajectory(const std::string& path, const std::vector<std::string>& jointNames,
                     const Eigen::MatrixXd& trajectory, double dt);

}  // namespace relact::komo
