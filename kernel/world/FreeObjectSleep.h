#pragma once
// INTERNAL (includes Simbody): sleeping of resting free objects. A free object whose velocities
// stay below a threshold for a while is locked in place (MobilizedBody::lockAt at velocity
// level, u = 0) and left out of gravity, and the contact skips its pairs with fixed objects and
// other sleeping ones; a robot link or a moving object touching it, moveObject or
// setObjectVelocity wake it, with every sleeping object it rests against. docs/world.md says
// what it saves and why.
#include <Simbody.h>

#include <cstddef>
#include <vector>

#include "world/ContactForce.h"

namespace relact::internal {

struct SleepSettings {
  bool enabled = true;
  double linearSpeed = 0.005;  ///< m/s, of the object's centre
  double angularSpeed = 0.05;  ///< rad/s
  double restTime = 0.3;       ///< s below both before it sleeps
};

class FreeObjectSleep {
 public:
  /// bodies[i] carries object i's shape, carriers[i] translates it (the same body for a single
  /// Free mobilizer); fixed objects are Ground in both and never sleep. `state` realized to
  /// Model at least (u indices are read from it); contact.bodyAsleep sized to the bodies.
  void setUp(const SleepSettings& settings, double step,
             const std::vector<SimTK::MobilizedBody>& bodies,
             const std::vector<SimTK::MobilizedBody>& carriers, ContactData& contact,
             SimTK::Force::Gravity& gravity, const SimTK::State& state);

  /// After a step (velocities updated, contact.touching of that step's force evaluation):
  /// counts each awake object's resting time, puts those at rest long enough to sleep and wakes
  /// sleeping ones a robot link or a moving object touches. True when it locked or unlocked a
  /// mobilizer: `state` is then below Stage::Instance and must be realized again.
  bool update(SimTK::State& state);
  /// Wakes object i, if asleep, and every sleeping object touching it (transitively through
  /// sleeping ones). True if anything woke.
  bool wake(SimTK::State& state, std::size_t object);
  /// Wakes every sleeping object (a fixed object moved under them). True if anything woke.
  bool wakeAll(SimTK::State& state);

  bool asleep(std::size_t object) const { return object < asleep_.size() && asleep_[object]; }

 private:
  struct Velocity {
    int linear = -1, angular = -1;  ///< first of three u indices each; -1: not a free object
  };
  bool moving(const SimTK::State& state, std::size_t object) const;
  void sleep(SimTK::State& state, std::size_t object);
  void unlock(SimTK::State& state, std::size_t object);
  /// Object index of the free object a touch side belongs to, -1 otherwise (a robot link is -2).
  int sphereOwner(const ContactTouch& touch) const;
  int shapeOwner(const ContactTouch& touch) const;

  SleepSettings settings_;
  long long restStepsNeeded_ = 0;
  std::vector<SimTK::MobilizedBody> bodies_, carriers_;
  ContactData* contact_ = nullptr;
  SimTK::Force::Gravity* gravity_ = nullptr;
  std::vector<Velocity> velocity_;
  std::vector<long long> restSteps_;
  std::vector<char> asleep_;
  std::vector<char> moving_, robotTouch_;  ///< workspaces of update, per object
};

}  // namespace relact::internal
