#pragma once
// INTERNAL: builds the Simbody side of a RobotDescription. Includes Simbody, so only SimWorld.cpp,
// the world tests and the world benchmark include it (all compiled with -UNDEBUG, SPEC §6).
#include <Simbody.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "world/UrdfRobot.h"

namespace relact::internal {

SimTK::Vec3 toSimbody(const Eigen::Vector3d& v);
Eigen::Vector3d fromSimbody(const SimTK::Vec3& v);
SimTK::Transform toSimbody(const Eigen::Isometry3d& x);
Eigen::Isometry3d fromSimbody(const SimTK::Transform& x);

/// The robot inside a Simbody system. Link i's body frame is the URDF link frame.
struct SimbodyRobot {
  /// A joint that follows its leader: held by a Constraint::CoordinateCoupler.
  struct Mimic {
    SimTK::MobilizedBody body;
    int leader = -1;  ///< q index
    double multiplier = 1, offset = 0;
  };
  std::vector<SimTK::MobilizedBody> links;              ///< per link, description order
  std::vector<SimTK::MobilizedBody> coordinates;        ///< per q index: the body it moves
  std::vector<int> mobility;  ///< per q index: which of that mobilizer's q (and u) it is
  std::vector<SimTK::Force::MobilityLinearStop> stops;  ///< per q index (empty handle: none)
  std::vector<bool> hasStop;
  /// Links welded (directly or through welds) to ground: they cannot move, so need no contact.
  std::vector<bool> groundFixed;
  std::vector<Mimic> mimics;
  /// The floating joint's body (Simbody Free mobilizer), when the robot has a free base.
  SimTK::MobilizedBody floating;
  bool hasFloating = false;

  /// Index into the state's u of q index i.
  int uIndex(const SimTK::State& state, std::size_t i) const {
    return coordinates[i].getFirstUIndex(state) + mobility[i];
  }
};

/// Adds bodies, mobilizers (Pin, Slider, Planar, Free, Weld), mimic couplers and joint-limit
/// stops. The root link is welded
/// to ground at basePose. Throws InputError for an inertia Simbody rejects.
SimbodyRobot addRobotToSimbody(SimTK::SimbodyMatterSubsystem& matter,
                               SimTK::GeneralForceSubsystem& forces, const RobotDescription& robot,
                               const Eigen::Isometry3d& basePose);

/// Sets the joints (and the mimic joints that follow them); the free base stays where it is.
void setConfiguration(SimTK::State& state, const SimbodyRobot& robot, const Eigen::VectorXd& q);
Eigen::VectorXd configuration(const SimTK::State& state, const SimbodyRobot& robot);
Eigen::VectorXd velocities(const SimTK::State& state, const SimbodyRobot& robot);

/// For each coordinate the inertia it moves when every other joint is free, 1 / (M^-1)_ii, at
/// the state's configuration (realized to Position). Explicit integration at step h stays stable
/// for a spring k on that coordinate while sqrt(k / inertia) h < 2.
Eigen::VectorXd effectiveInertias(const SimTK::SimbodyMatterSubsystem& matter,
                                  const SimTK::State& state, const SimbodyRobot& robot);

/// Sets the joint stops' stiffness from the effective inertias so that they ring at 0.5 / step
/// rad/s: as stiff as the integrator allows, with margin.
void tuneStops(const SimTK::SimbodyMatterSubsystem& matter, SimTK::State& state,
               const SimbodyRobot& robot, double step);

}  // namespace relact::internal
