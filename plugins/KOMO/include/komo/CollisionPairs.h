#pragma once
// Which (collision body, object) pairs the collision constraint holds. A pair whose body no
// motion of the joints can carry far enough from the object to keep the margin (a link next to
// the base, turned only about an axis through it, above a table under the base) is left out and
// reported instead: iterating on it could only end in "no feasible solution".
#include <relact/KinematicModel.h>

#include <string>
#include <vector>

#include "komo/Specs.h"

namespace relact::komo {

/// The world object called `name`, or null.
const ObjectInfo* findObject(const std::vector<ObjectInfo>& objects, const std::string& name);
/// "table, objA" (or "none"), for messages that list what there is.
std::string objectNames(const std::vector<ObjectInfo>& objects);

/// The objects the collision constraint keeps the robot away from: those the specs list, or all
/// of `world` when the list is empty. The one place that decides what KOMO plans around.
/// Throws SpecsError naming the key when a listed object does not exist.
std::vector<ObjectInfo> collisionObjects(const Specs& specs, const std::vector<ObjectInfo>& world);

/// An upper bound on how far any point of collision body `body` can move from where it is in
/// `data` (after forwardKinematics), over every motion of the joints within their limits: a
/// revolute joint moves a point at most the chord of its circle about the joint's axis, a
/// prismatic joint its range. Infinite when an unlimited prismatic or a planar joint moves it.
/// Without `withinLimits` (the plan does not hold the joint limits) every joint turns freely.
double motionBound(const KinematicModel& model, const KinematicData& data, int body,
                   bool withinLimits);

/// Per coordinate j of q, a bound on |dp/dq_j| for every point p of collision body `body` at
/// every configuration: along any path in joint space the body moves at most
/// sum_j rate[j] |dq_j|. From the joint chain as placed in `data`: a revolute joint's rate is the
/// length of the chain from its origin to the point (which no joint motion changes), a
/// prismatic joint's 1; infinite behind a prismatic or planar joint without limits.
Eigen::VectorXd motionRates(const KinematicModel& model, const KinematicData& data, int body);

struct CollisionPair {
  int body = -1;    ///< index into KinematicModel::collisionBodies()
  int object = -1;  ///< index into the problem's obstacles
};

/// A pair the constraint cannot hold: at the start the body is `distance` from the object and
/// no motion moves it more than `reach`, and distance + reach < margin.
struct UnmovablePair {
  CollisionPair pair;
  double distance = 0;
  double reach = 0;
};

struct CollisionPairs {
  std::vector<CollisionPair> constrained;
  std::vector<UnmovablePair> unmovable;
};

/// Sorts every pair of a body on a moving link and an object into constrained and unmovable, at
/// the start configuration in `start` (after forwardKinematics). Bodies on links no joint moves
/// are in neither: nothing takes the base off what it stands on.
CollisionPairs collisionPairs(const KinematicModel& model, const KinematicData& start,
                              const std::vector<ObjectInfo>& objects, double margin,
                              bool withinLimits);

}  // namespace relact::komo
