#pragma once
// Reads a trajectory file (docs/trajectory-format.md) and samples it in time.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace relact::runtrajectory {

struct Trajectory {
  std::vector<std::string> joints;
  std::vector<double> t;           ///< strictly increasing, t[0] == 0
  std::vector<Eigen::VectorXd> q;  ///< one configuration per row
  std::vector<Eigen::VectorXd> v;  ///< velocity at each row (finite differences)

  double duration() const { return t.back(); }
  /// q and qdot at time s: linear in q between rows, velocities interpolated between rows;
  /// before 0 the first row, after the end the last row at rest.
  void sample(double s, Eigen::VectorXd& qOut, Eigen::VectorXd& qdotOut) const;
};

/// Reads and validates `path`. `expectedJoints` is the robot's jointNames(); a different
/// count or different names is a wrong-dimension file. Throws relact::FileException with a
/// message naming the file and, for a malformed line, the line number.
Trajectory readTrajectory(const std::string& path, const std::vector<std::string>& expectedJoints);

}  // namespace relact::runtrajectory
