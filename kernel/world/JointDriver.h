#pragma once
// INTERNAL (includes Simbody): the robot's simulated low-level controller, a Simbody force.
#include <Simbody.h>

#include <Eigen/Core>
#include <mutex>
#include <vector>

#include "world/SimbodyRobot.h"
#include "world/WorldSpec.h"

namespace relact::internal {

/// Data the driver shares with SimWorld. The reference is written by any thread under `mutex`;
/// `applied` is written by the integrating thread only.
struct JointDriverData {
  DriverSpec spec;
  Eigen::VectorXd lower, upper, effort;  ///< effort: +inf where the URDF gives none
  Eigen::VectorXd damping;               ///< URDF joint damping, capped for the step size
  mutable std::mutex mutex;
  Eigen::VectorXd qRef, qdotRef;
  mutable Eigen::VectorXd applied;  ///< driver torque of the last evaluation
};

/// tau = clamp(M(q) (kp (clamp(q_ref) - q) + kd (qdot_ref - qdot)) + g(q), -effort, effort),
/// plus the URDF's viscous joint damping. Scaling the PD by the mass matrix gives every joint
/// the same closed-loop bandwidth sqrt(kp) whatever it carries, so one gain pair is stable at a
/// 1 ms explicit step for the wrist and the shoulder alike.
class JointDriver : public SimTK::Force::Custom::Implementation {
 public:
  JointDriver(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Force::Gravity& gravity,
              const SimbodyRobot& robot, const JointDriverData& data);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  void readReference() const;
  void driverTorque(const SimTK::State& state) const;
  /// q and u indices of the joints (fixed once the system is built; locks do not move them).
  void cacheIndices(const SimTK::State& state) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::Force::Gravity gravity_;
  const SimbodyRobot& robot_;
  const JointDriverData& data_;
  // Workspaces, sized once: calcForce runs every step and must not allocate.
  mutable Eigen::VectorXd qRef_, qdotRef_;
  mutable std::vector<int> qIndex_, uIndex_;
  mutable SimTK::Vector acceleration_, torque_;
  mutable SimTK::Vector_<SimTK::SpatialVec> bodyAcceleration_, bodyForce_;
};

}  // namespace relact::internal
