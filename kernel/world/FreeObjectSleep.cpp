#include "world/FreeObjectSleep.h"

#include <cmath>

namespace relact::internal {

void FreeObjectSleep::setUp(const SleepSettings& settings, double step,
                            const std::vector<SimTK::MobilizedBody>& bodies,
                            const std::vector<SimTK::MobilizedBody>& carriers, ContactData& contact,
                            SimTK::Force::Gravity& gravity, const SimTK::State& state) {
  settings_ = settings;
  restStepsNeeded_ = std::max(1LL, std::llround(settings.restTime / step));
  bodies_ = bodies;
  carriers_ = carriers;
  contact_ = &contact;
  gravity_ = &gravity;
  const std::size_t n = bodies.size();
  velocity_.assign(n, Velocity{});
  restSteps_.assign(n, 0);
  asleep_.assign(n, 0);
  moving_.assign(n, 0);
  robotTouch_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (bodies[i].getMobilizedBodyIndex() == SimTK::GroundIndex) continue;
    const int body = bodies[i].getFirstUIndex(state);
    if (carriers[i].getMobilizedBodyIndex() == bodies[i].getMobilizedBodyIndex()) {
      velocity_[i] = {body + 3, body};  // a Free mobilizer: u = (angular, linear)
    } else {
      velocity_[i] = {carriers[i].getFirstUIndex(state), body};  // Translation, then Ball
    }
  }
}

bool FreeObjectSleep::moving(const SimTK::State& state, std::size_t i) const {
  const SimTK::Vector& u = state.getU();
  const Velocity& v = velocity_[i];
  auto norm = [&u](int first) {
    return std::sqrt(u[first] * u[first] + u[first + 1] * u[first + 1] +
                     u[first + 2] * u[first + 2]);
  };
  return norm(v.linear) > settings_.linearSpeed || norm(v.angular) > settings_.angularSpeed;
}

int FreeObjectSleep::sphereOwner(const ContactTouch& touch) const {
  const int object = contact_->spheres[contact_->pairs[touch.pair].sphere].object;
  return object < 0 ? -2 : object;
}

int FreeObjectSleep::shapeOwner(const ContactTouch& touch) const {
  const int shape = contact_->pairs[touch.pair].shape;
  return shape < static_cast<int>(velocity_.size()) && velocity_[shape].linear >= 0 ? shape : -1;
}

bool FreeObjectSleep::update(SimTK::State& state) {
  if (!settings_.enabled) return false;
  const std::size_t n = velocity_.size();
  for (std::size_t i = 0; i < n; ++i) {
    moving_[i] = velocity_[i].linear >= 0 && !asleep_[i] && moving(state, i);
    robotTouch_[i] = 0;
  }
  // What touches what in this step's contact: a sleeping object touched by a robot link or a
  // moving object wakes; an awake one touched by a robot link (held, pushed) stays awake.
  std::vector<std::size_t> toWake;
  for (const ContactTouch& touch : contact_->touching) {
    const int a = sphereOwner(touch), b = shapeOwner(touch);
    auto touchedBy = [&](int object, int other) {
      if (object < 0) return;
      if (other == -2) robotTouch_[object] = 1;
      const bool pushed = other == -2 || (other >= 0 && moving_[other]);
      if (asleep_[object] && pushed) toWake.push_back(static_cast<std::size_t>(object));
    };
    touchedBy(a, b);
    touchedBy(b, a);
  }
  bool changed = false;
  for (std::size_t i : toWake) changed = wake(state, i) || changed;
  for (std::size_t i = 0; i < n; ++i) {
    if (velocity_[i].linear < 0 || asleep_[i]) continue;
    restSteps_[i] = moving_[i] || robotTouch_[i] ? 0 : restSteps_[i] + 1;
    if (restSteps_[i] < restStepsNeeded_) continue;
    sleep(state, i);
    changed = true;
  }
  return changed;
}

void FreeObjectSleep::sleep(SimTK::State& state, std::size_t i) {
  // Velocity-level lock at zero: udot = 0 and u = 0, so the semi-explicit step leaves q alone,
  // and Simbody's articulated-body pass treats the mobilizers as prescribed.
  auto lock = [&state](const SimTK::MobilizedBody& b) {
    if (b.getNumU(state) == 3) {
      b.lockAt(state, SimTK::Vec3(0), SimTK::Motion::Velocity);
    } else {
      b.lockAt(state, SimTK::Vec6(0), SimTK::Motion::Velocity);
    }
  };
  lock(bodies_[i]);
  if (carriers_[i].getMobilizedBodyIndex() != bodies_[i].getMobilizedBodyIndex())
    lock(carriers_[i]);
  // lockAt prescribes u but leaves the state's u as it was (Simbody 3.7; integrators call
  // System::prescribe each step, this loop does not): zero them here.
  SimTK::Vector& u = state.updU();
  for (int k = 0; k < 3; ++k) u[velocity_[i].linear + k] = u[velocity_[i].angular + k] = 0;
  gravity_->setBodyIsExcluded(state, bodies_[i], true);
  asleep_[i] = 1;
  contact_->bodyAsleep[bodies_[i].getMobilizedBodyIndex()] = 1;
  ++contact_->sleepVersion;
}

void FreeObjectSleep::unlock(SimTK::State& state, std::size_t i) {
  bodies_[i].unlock(state);
  if (carriers_[i].getMobilizedBodyIndex() != bodies_[i].getMobilizedBodyIndex())
    carriers_[i].unlock(state);
  gravity_->setBodyIsExcluded(state, bodies_[i], false);
  asleep_[i] = 0;
  restSteps_[i] = 0;
  contact_->bodyAsleep[bodies_[i].getMobilizedBodyIndex()] = 0;
  ++contact_->sleepVersion;
}

bool FreeObjectSleep::wake(SimTK::State& state, std::size_t object) {
  if (!asleep(object)) return false;
  // The island: sleeping objects touching a woken one (the tower on a pushed block) wake too,
  // found through the touches kept for sleeping pairs.
  std::vector<std::size_t> pending{object};
  unlock(state, object);
  while (!pending.empty()) {
    const std::size_t i = pending.back();
    pending.pop_back();
    for (const ContactTouch& touch : contact_->staticTouches) {
      const int a = sphereOwner(touch), b = shapeOwner(touch);
      const int other = a == static_cast<int>(i) ? b : b == static_cast<int>(i) ? a : -1;
      if (other < 0 || !asleep_[other]) continue;
      unlock(state, static_cast<std::size_t>(other));
      pending.push_back(static_cast<std::size_t>(other));
    }
  }
  return true;
}

bool FreeObjectSleep::wakeAll(SimTK::State& state) {
  bool changed = false;
  for (std::size_t i = 0; i < asleep_.size(); ++i)
    if (asleep_[i]) {
      unlock(state, i);
      changed = true;
    }
  return changed;
}

}  // namespace relact::internal
