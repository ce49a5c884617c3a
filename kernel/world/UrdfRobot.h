#pragma once
// URDF (urdfdom) -> an Eigen-only robot description: the kinematic tree, masses, inertias and
// collision geometry. Both the planners' relact::KinematicModel and the Simbody simulation are
// built from this one description, so they cannot disagree.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "relact/KinematicModel.h"
#include "relact/Shapes.h"
#include "world/ConvexHull.h"
#include "world/WorldSpec.h"

namespace relact::internal {

/// One collision primitive of a link, in link coordinates.
struct LinkGeometry {
  relact::Shape shape;  ///< Box, Sphere, Cylinder (URDF) or Capsule (approximated mesh)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct LinkDescription {
  std::string name;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, link axes
  std::vector<LinkGeometry> geometry;
  /// Convex hulls of the link's collision meshes (link frame) and the spheres fitted around
  /// them: contact and the planners' distances both use these spheres.
  std::vector<ConvexHull> hulls;
  std::vector<relact::CollisionBody> meshSpheres;
  std::vector<relact::LinkVisual> visuals;
};

/// Links ordered parent before child (link 0 is the root); joints[i] has childLink i + 1.
struct RobotDescription {
  std::string file;
  std::vector<LinkDescription> links;
  std::vector<relact::KinematicJoint> joints;
  std::vector<double> damping;  ///< per joint, URDF <dynamics damping>, N m s/rad or N s/m
  std::vector<relact::CollisionBody> collision;  ///< spheres and capsules, from `geometry`
  std::vector<std::string> warnings;
};

struct RobotLoadOptions {
  /// Repair a slightly unphysical inertia (triangle inequality broken by a little) to the
  /// nearest physical one, with a warning; false: an InputError instead.
  bool repairInertia = true;
  /// Make the URDF's root a free base (a floating joint from a massless "world" link), for
  /// descriptions whose root is the robot's body, as humanoid and mobile-base URDFs often are.
  bool floatingBase = false;
};

/// Parses and checks a URDF. Throws InputError naming the file (and urdfdom's complaint).
/// Collision meshes (STL, OBJ, VTP via Simbody's PolygonalMesh) become convex hulls with fitted
/// spheres; missing or unreadable ones capsules between joint origins, with a warning.
/// Massless moving links get a tiny inertia, with a warning.
/// An unphysical inertia is repaired with a warning, or refused, as `options` say.
RobotDescription loadRobotDescription(const std::string& urdfPath,
                                      const RobotLoadOptions& options = {});

/// The planners' kinematic model of a description, with the scenario's frame aliases.
/// Throws InputError for an alias on an unknown link.
std::shared_ptr<const relact::KinematicModel> buildKinematicModel(
    const RobotDescription& robot, const std::vector<FrameAlias>& frames,
    const Eigen::Isometry3d& basePose = Eigen::Isometry3d::Identity());

/// loadRobotDescription + buildKinematicModel.
std::shared_ptr<const relact::KinematicModel> loadKinematicModel(
    const std::string& urdfPath, const std::vector<FrameAlias>& frames);

/// Bounding sphere/capsule of one collision primitive (what KinematicModel::collisionBodies holds).
relact::CollisionBody boundingCollisionBody(int link, const LinkGeometry& geometry);

}  // namespace relact::internal
