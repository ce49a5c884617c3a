#pragma once
// INTERNAL (includes Simbody): penalty contact between spheres (on robot links and free
// objects) and the scenario's primitive objects, as one Simbody force. See docs/world.md for
// why this and not Simbody's CompliantContactSubsystem.
#include <Simbody.h>

#include <mutex>
#include <string>
#include <vector>

#include "relact/Shapes.h"
#include "relact/World.h"

namespace relact::internal {

/// A contact sphere fixed on a body.
struct ContactSphere {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 center;  ///< body frame
  double radius = 0;
  std::string owner;  ///< link or object name, for ContactInfo
  int object = -1;    ///< index of the object it belongs to, -1 for a robot link
};

/// An object's shape as the spheres meet it.
struct ContactShape {
  relact::Shape shape;
  SimTK::MobilizedBodyIndex body;  ///< Ground for a fixed object
  SimTK::Transform pose;           ///< fixed objects: in Ground (moveObject changes it)
  double boundingRadius = 0;
  std::string name;
  /// Half the edges of the box about the shape's origin, along its axes, that contains it.
  SimTK::Vec3 halfExtent{0};
};

/// Half the edges of the smallest box about the shape's origin (shape axes) containing it.
SimTK::Vec3 boundingHalfExtent(const relact::Shape& shape);

/// One touching sphere-shape pair of a force evaluation, by index: the names of a
/// relact::ContactInfo are looked up only when someone reads the contacts (see contactInfos).
struct ContactTouch {
  int pair = -1;
  double depth = 0;
  SimTK::Vec3 point;  ///< Ground
};

/// One sphere-shape pair that may touch, with its spring, damper and friction regularisation
/// chosen from the pair's effective mass so the explicit step stays stable.
struct ContactPair {
  int sphere = -1, shape = -1;
  double stiffness = 0, damping = 0, frictionDamping = 0;
};

/// The pairs between the spheres of one body and one shape (consecutive in ContactData::pairs),
/// skipped together when the body's spheres cannot reach the shape: most of a cluttered
/// world's pairs are far apart, and one test per body and shape is cheaper than one per sphere.
struct ContactGroup {
  SimTK::MobilizedBodyIndex body;
  int shape = -1;
  int first = 0, count = 0;  ///< into pairs
  double reach = 0;          ///< largest |centre| + radius of the group's spheres (body frame)
};

struct ContactData {
  std::vector<ContactSphere> spheres;
  std::vector<ContactShape> shapes;
  std::vector<ContactPair> pairs;
  std::vector<ContactGroup> groups;  ///< every pair in exactly one; see groupPairs
  /// The bodies the groups read (sphere bodies, free objects' bodies), Ground excluded: the
  /// massless carriers of free objects and sphere-less links need no pose per evaluation.
  std::vector<SimTK::MobilizedBodyIndex> bodies;
  double friction = 0.5;
  mutable std::mutex poseMutex;  ///< guards shapes[i].pose of fixed objects
  /// Of the last evaluation; its capacity stays, so a step allocates nothing.
  mutable std::vector<ContactTouch> touching;
  /// By MobilizedBodyIndex: the body sleeps (FreeObjectSleep). A group whose body and shape are
  /// both asleep or fixed is not evaluated: nothing there moves, and a locked body ignores its
  /// forces. Its touches, which stay as they were, are kept in staticTouches.
  std::vector<char> bodyAsleep;
  int sleepVersion = 0;                             ///< changes with bodyAsleep
  mutable std::vector<ContactTouch> staticTouches;  ///< of the groups not evaluated
};

/// Sorts data.pairs by (sphere body, shape) and fills data.groups.
void groupPairs(ContactData& data);

/// The touching pairs as relact::ContactInfo: one entry per (link or object, shape), at the
/// deepest of its spheres, in the order the pairs were first met.
std::vector<relact::ContactInfo> contactInfos(const ContactData& data,
                                              const std::vector<ContactTouch>& touching);

class ContactForce : public SimTK::Force::Custom::Implementation {
 public:
  ContactForce(const SimTK::SimbodyMatterSubsystem& matter, const ContactData& data);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  void applyPair(int pairIndex, const SimTK::Transform& shapePose,
                 SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const;
  /// Depth (> 0 when touching), outward normal and surface point of a pair, from bodyPoses_.
  struct Penetration {
    double depth = 0;
    SimTK::Vec3 normal, point;
  };
  bool penetration(int pairIndex, const SimTK::Transform& shapePose, Penetration& out) const;
  bool groupIsStatic(const ContactGroup& group) const;
  /// After a change of data_.sleepVersion: which groups and bodies are evaluated, and the touches
  /// of the groups skipped because both sides sleep or are fixed, at the current poses.
  void sortOutSleepers() const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  const ContactData& data_;
  /// World velocity of a point moving with `body`, from bodyVelocities_.
  SimTK::Vec3 pointVelocity(SimTK::MobilizedBodyIndex body, const SimTK::Vec3& point) const;

  mutable std::vector<SimTK::Transform> bodyPoses_;  ///< by MobilizedBodyIndex, per evaluation
  mutable std::vector<SimTK::SpatialVec> bodyVelocities_;  ///< ground frame, per evaluation
  mutable int sleepVersion_ = -1;          ///< data_.sleepVersion of the lists below
  mutable std::vector<int> activeGroups_;  ///< groups with a side that can move
  mutable std::vector<SimTK::MobilizedBodyIndex> awakeBodies_;  ///< of data_.bodies
};

}  // namespace relact::internal
