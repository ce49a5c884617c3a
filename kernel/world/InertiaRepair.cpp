#include "world/InertiaRepair.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>

namespace relact::internal {
namespace {

/// Simbody checks the triangle inequality with a small tolerance; leave a margin above it so
/// that the repaired tensor is accepted after the rotation back to link axes.
constexpr double kSlack = 1e-9;

std::string moments(const Eigen::Vector3d& m) {
  char text[96];
  std::snprintf(text, sizeof text, "%.6g, %.6g, %.6g", m[0], m[1], m[2]);
  return text;
}

}  // namespace

InertiaCheck checkInertia(const Eigen::Matrix3d& inertia) {
  InertiaCheck out;
  out.repaired = inertia;
  const Eigen::Matrix3d symmetric = (inertia + inertia.transpose()) / 2;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(symmetric);
  const Eigen::Vector3d given = eigen.eigenvalues();  // ascending
  const double largest = std::max(given[2], 0.0);
  // Below this a violation is rounding (Simbody tolerates it too): not worth a warning.
  const double tolerance = kSlack * std::max(given.cwiseAbs().sum(), 1e-9);
  const double excess = given[2] - given[0] - given[1];
  const bool asymmetric = (inertia - symmetric).cwiseAbs().maxCoeff() > 1e-12 * (1 + largest);
  if (given[0] >= -tolerance && excess <= tolerance && !asymmetric) return out;
  Eigen::Vector3d m = given.cwiseMax(0.0);
  // Sorted, only I1 + I2 >= I3 can fail; its projection moves all three moments by a third.
  const double remaining = m[2] - m[0] - m[1];
  if (remaining > -tolerance) {
    const double shift = (remaining + tolerance) / 3;
    m += Eigen::Vector3d(shift, shift, -shift);
  }
  const double moved = (m - given).cwiseAbs().maxCoeff();
  out.physical = false;
  out.problem = "principal moments " + moments(given) +
                (given[0] < 0 ? " include a negative one" : " break I1 + I2 >= I3");
  if (asymmetric) out.problem = "tensor is not symmetric";
  out.repairable = !asymmetric && largest > 0 && moved <= kMaxRepairFraction * largest;
  out.repaired = eigen.eigenvectors() * m.asDiagonal() * eigen.eigenvectors().transpose();
  out.change = "principal moments now " + moments(m);
  return out;
}

}  // namespace relact::internal
