#pragma once
// Hand-written URDF inertias often break the triangle inequality of the principal moments
// (I1 + I2 >= I3) by a little; Simbody refuses them. This finds the nearest physical inertia.
#include <Eigen/Core>
#include <string>

namespace relact::internal {

struct InertiaCheck {
  bool physical = true;       ///< the tensor as given is a rigid body's
  bool repairable = true;     ///< close enough to physical to repair without guessing
  Eigen::Matrix3d repaired;   ///< the nearest physical tensor (== the input when physical)
  std::string problem;        ///< "principal moments 0.01, 0.02, 0.035 break I1 + I2 >= I3"
  std::string change;         ///< "principal moments now 0.0117, 0.0217, 0.0333"
};

/// Checks a symmetric inertia tensor (about the centre of mass) and finds the nearest physical
/// one in the Frobenius norm with the same principal axes: principal moments projected onto
/// {I_i >= 0, I_i + I_j >= I_k}. A violation above kMaxRepairFraction of the largest moment is
/// not repaired (that tensor is wrong, not rounded).
InertiaCheck checkInertia(const Eigen::Matrix3d& inertia);

constexpr double kMaxRepairFraction = 0.25;

}  // namespace relact::internal
