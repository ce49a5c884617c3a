#include "world/ContactForce.h"

#include <algorithm>
#include <cmath>

#include "relact/ShapeGeometry.h"

namespace relact::internal {
namespace {

/// Below this sliding speed friction is viscous (regularised Coulomb), so resting contact
/// needs no stick-slip state.
constexpr double kFrictionTransitionSpeed = 0.01;  // m/s

}  // namespace

void groupPairs(ContactData& data) {
  auto key = [&data](const ContactPair& p) {
    return std::make_pair(static_cast<int>(data.spheres[p.sphere].body), p.shape);
  };
  std::stable_sort(data.pairs.begin(), data.pairs.end(),
                   [&key](const ContactPair& a, const ContactPair& b) { return key(a) < key(b); });
  data.groups.clear();
  for (int i = 0; i < static_cast<int>(data.pairs.size()); ++i) {
    const ContactSphere& sphere = data.spheres[data.pairs[i].sphere];
    if (data.groups.empty() || i == 0 || key(data.pairs[i]) != key(data.pairs[i - 1]))
      data.groups.push_back({sphere.body, data.pairs[i].shape, i, 0, 0.0});
    ContactGroup& group = data.groups.back();
    ++group.count;
    group.reach = std::max(group.reach, sphere.center.norm() + sphere.radius);
  }
  data.bodies.clear();
  for (const ContactGroup& group : data.groups)
    for (SimTK::MobilizedBodyIndex b : {group.body, data.shapes[group.shape].body})
      if (b != SimTK::GroundIndex) data.bodies.push_back(b);
  std::sort(data.bodies.begin(), data.bodies.end());
  data.bodies.erase(std::unique(data.bodies.begin(), data.bodies.end()), data.bodies.end());
}

SimTK::Vec3 boundingHalfExtent(const relact::Shape& s) {
  return SimTK::Vec3(relact::supportLocal(s, Eigen::Vector3d::UnitX()),
                     relact::supportLocal(s, Eigen::Vector3d::UnitY()),
                     relact::supportLocal(s, Eigen::Vector3d::UnitZ()));
}

std::vector<relact::ContactInfo> contactInfos(const ContactData& data,
                                              const std::vector<ContactTouch>& touching) {
  std::vector<relact::ContactInfo> out;
  for (const ContactTouch& t : touching) {
    const ContactPair& pair = data.pairs[t.pair];
    const std::string& a = data.spheres[pair.sphere].owner;
    const std::string& b = data.shapes[pair.shape].name;
    const Eigen::Vector3d at(t.point[0], t.point[1], t.point[2]);
    auto same = [&](const relact::ContactInfo& c) { return c.bodyA == a && c.bodyB == b; };
    auto known = std::find_if(out.begin(), out.end(), same);
    if (known == out.end()) {
      out.push_back({a, b, t.depth, at});
    } else if (t.depth > known->depth) {
      known->depth = t.depth;
      known->point = at;
    }
  }
  return out;
}

ContactForce::ContactForce(const SimTK::SimbodyMatterSubsystem& matter, const ContactData& data)
    : matter_(matter), data_(data) {}

SimTK::Vec3 ContactForce::pointVelocity(SimTK::MobilizedBodyIndex body,
                                        const SimTK::Vec3& point) const {
  const SimTK::SpatialVec& v = bodyVelocities_[body];  // angular, linear of the body origin
  return v[1] + v[0] % (point - bodyPoses_[body].p());
}

/// Whether a ball of `radius` about `local` (shape frame) may overlap the shape: inside its
/// bounding sphere and its bounding box, each grown by the radius. A table or the floor is a
/// wide box that every nearby sphere is inside the bounding sphere of, but not of its box.
bool mayTouch(const ContactShape& shape, const SimTK::Vec3& local, double radius) {
  if (local.normSqr() > SimTK::square(shape.boundingRadius + radius)) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(local[axis]) > shape.halfExtent[axis] + radius) return false;
  return true;
}

bool ContactForce::penetration(int pairIndex, const SimTK::Transform& shapePose,
                               Penetration& out) const {
  const ContactPair& pair = data_.pairs[pairIndex];
  const ContactSphere& sphere = data_.spheres[pair.sphere];
  const ContactShape& shape = data_.shapes[pair.shape];
  const SimTK::Vec3 center = bodyPoses_[sphere.body] * sphere.center;
  const SimTK::Vec3 local = ~shapePose * center;
  if (!mayTouch(shape, local, sphere.radius)) return false;
  const relact::ShapeDistance surface =
      relact::shapeDistanceLocal(shape.shape, Eigen::Vector3d(local[0], local[1], local[2]));
  out.depth = sphere.radius - surface.distance;
  if (out.depth <= 0) return false;
  out.normal =
      shapePose.R() * SimTK::Vec3(surface.normal.x(), surface.normal.y(), surface.normal.z());
  out.point = center - out.normal * (sphere.radius - out.depth);
  return true;
}

void ContactForce::applyPair(int pairIndex, const SimTK::Transform& shapePose,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
  Penetration p;
  if (!penetration(pairIndex, shapePose, p)) return;
  const ContactPair& pair = data_.pairs[pairIndex];
  const ContactSphere& sphere = data_.spheres[pair.sphere];
  const ContactShape& shape = data_.shapes[pair.shape];
  const SimTK::Vec3& normal = p.normal;
  // Equal and opposite forces at one point on the shape's surface conserve momentum.
  const SimTK::Vec3& point = p.point;
  const SimTK::Vec3 velocity = pointVelocity(sphere.body, point) - pointVelocity(shape.body, point);
  const double approach = -(~velocity * normal);
  const double normalForce = std::max(0.0, pair.stiffness * p.depth + pair.damping * approach);
  const SimTK::Vec3 slip = velocity - (~velocity * normal) * normal;
  const double maxFriction = data_.friction * normalForce;
  double frictionGain = std::min(maxFriction / kFrictionTransitionSpeed, pair.frictionDamping);
  if (frictionGain * slip.norm() > maxFriction) frictionGain = maxFriction / slip.norm();
  const SimTK::Vec3 force = normalForce * normal - frictionGain * slip;
  // What MobilizedBody::applyForceToBodyPoint adds, from the poses cached above.
  bodyForces[sphere.body] +=
      SimTK::SpatialVec((point - bodyPoses_[sphere.body].p()) % force, force);
  bodyForces[shape.body] -= SimTK::SpatialVec((point - bodyPoses_[shape.body].p()) % force, force);
  data_.touching.push_back({pairIndex, p.depth, point});
}

bool ContactForce::groupIsStatic(const ContactGroup& group) const {
  auto still = [this](SimTK::MobilizedBodyIndex b) {
    return b == SimTK::GroundIndex ||
           (b < static_cast<int>(data_.bodyAsleep.size()) && data_.bodyAsleep[b]);
  };
  return still(group.body) && still(data_.shapes[group.shape].body);
}

void ContactForce::sortOutSleepers() const {
  activeGroups_.clear();
  data_.staticTouches.clear();
  for (int g = 0; g < static_cast<int>(data_.groups.size()); ++g) {
    const ContactGroup& group = data_.groups[g];
    if (!groupIsStatic(group)) {
      activeGroups_.push_back(g);
      continue;
    }
    const ContactShape& shape = data_.shapes[group.shape];
    const SimTK::Transform& pose =
        shape.body == SimTK::GroundIndex ? shape.pose : bodyPoses_[shape.body];
    if (!mayTouch(shape, ~pose * bodyPoses_[group.body].p(), group.reach)) continue;
    for (int i = group.first; i < group.first + group.count; ++i) {
      Penetration p;
      if (penetration(i, pose, p)) data_.staticTouches.push_back({i, p.depth, p.point});
    }
  }
  awakeBodies_.clear();
  for (SimTK::MobilizedBodyIndex b : data_.bodies)
    if (b >= static_cast<int>(data_.bodyAsleep.size()) || !data_.bodyAsleep[b])
      awakeBodies_.push_back(b);
  sleepVersion_ = data_.sleepVersion;
}

void ContactForce::calcForce(const SimTK::State& state,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  data_.touching.clear();
  if (data_.pairs.empty()) return;
  // Each body's pose and velocity once per evaluation: Simbody's per-call cache lookup costs
  // more than the sphere test it feeds. A sleeping body's stay as they were when it fell asleep
  // (it is locked, at rest).
  if (bodyPoses_.empty()) {  // Ground's entries stay: identity, at rest
    bodyPoses_.resize(matter_.getNumBodies());
    bodyVelocities_.assign(matter_.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0)));
  }
  const bool sleepersChanged = sleepVersion_ != data_.sleepVersion;
  for (SimTK::MobilizedBodyIndex b : sleepersChanged ? data_.bodies : awakeBodies_) {
    const SimTK::MobilizedBody& body = matter_.getMobilizedBody(b);
    bodyPoses_[b] = body.getBodyTransform(state);
    bodyVelocities_[b] = body.getBodyVelocity(state);
  }
  std::lock_guard<std::mutex> lock(data_.poseMutex);
  if (sleepersChanged) sortOutSleepers();
  for (int g : activeGroups_) {
    const ContactGroup& group = data_.groups[g];
    const ContactShape& shape = data_.shapes[group.shape];
    const SimTK::Transform& pose =
        shape.body == SimTK::GroundIndex ? shape.pose : bodyPoses_[shape.body];
    // Every sphere of the group lies within `reach` of its body's origin.
    if (!mayTouch(shape, ~pose * bodyPoses_[group.body].p(), group.reach)) continue;
    for (int i = group.first; i < group.first + group.count; ++i) applyPair(i, pose, bodyForces);
  }
}

}  // namespace relact::internal
