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
}

ContactForce::ContactForce(const SimTK::SimbodyMatterSubsystem& matter, const ContactData& data)
    : matter_(matter), data_(data) {}

void ContactForce::record(const std::string& a, const std::string& b, double depth,
                          const SimTK::Vec3& point) const {
  const Eigen::Vector3d at(point[0], point[1], point[2]);
  for (relact::ContactInfo& c : data_.touching) {
    if (c.bodyA == a && c.bodyB == b) {
      if (depth > c.depth) {
        c.depth = depth;
        c.point = at;
      }
      return;
    }
  }
  data_.touching.push_back({a, b, depth, at});
}

SimTK::Vec3 ContactForce::pointVelocity(SimTK::MobilizedBodyIndex body,
                                        const SimTK::Vec3& point) const {
  const SimTK::SpatialVec& v = bodyVelocities_[body];  // angular, linear of the body origin
  return v[1] + v[0] % (point - bodyPoses_[body].p());
}

void ContactForce::applyPair(const ContactPair& pair,
                             const SimTK::Transform& shapePose,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
  const ContactSphere& sphere = data_.spheres[pair.sphere];
  const ContactShape& shape = data_.shapes[pair.shape];
  const SimTK::Vec3 center = bodyPoses_[sphere.body] * sphere.center;
  const SimTK::Vec3 local = ~shapePose * center;
  if (local.normSqr() > SimTK::square(shape.boundingRadius + sphere.radius)) return;
  const relact::ShapeDistance surface =
      relact::shapeDistanceLocal(shape.shape, Eigen::Vector3d(local[0], local[1], local[2]));
  const double depth = sphere.radius - surface.distance;
  if (depth <= 0) return;
  const SimTK::Vec3 normal =
      shapePose.R() * SimTK::Vec3(surface.normal.x(), surface.normal.y(), surface.normal.z());
  // Equal and opposite forces at one point on the shape's surface conserve momentum.
  const SimTK::Vec3 point = center - normal * (sphere.radius - depth);
  const SimTK::Vec3 velocity =
      pointVelocity(sphere.body, point) - pointVelocity(shape.body, point);
  const double approach = -(~velocity * normal);
  const double normalForce = std::max(0.0, pair.stiffness * depth + pair.damping * approach);
  const SimTK::Vec3 slip = velocity - (~velocity * normal) * normal;
  const double maxFriction = data_.friction * normalForce;
  double frictionGain = std::min(maxFriction / kFrictionTransitionSpeed, pair.frictionDamping);
  if (frictionGain * slip.norm() > maxFriction) frictionGain = maxFriction / slip.norm();
  const SimTK::Vec3 force = normalForce * normal - frictionGain * slip;
  // What MobilizedBody::applyForceToBodyPoint adds, from the poses cached above.
  bodyForces[sphere.body] +=
      SimTK::SpatialVec((point - bodyPoses_[sphere.body].p()) % force, force);
  bodyForces[shape.body] -= SimTK::SpatialVec((point - bodyPoses_[shape.body].p()) % force, force);
  record(sphere.owner, shape.name, depth, point);
}

void ContactForce::calcForce(const SimTK::State& state,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  data_.touching.clear();
  if (data_.pairs.empty()) return;
  // Each body's pose and velocity once per evaluation: Simbody's per-call cache lookup costs
  // more than the sphere test it feeds.
  bodyPoses_.resize(matter_.getNumBodies());
  bodyVelocities_.resize(matter_.getNumBodies());
  for (SimTK::MobilizedBodyIndex b(0); b < matter_.getNumBodies(); ++b) {
    const SimTK::MobilizedBody& body = matter_.getMobilizedBody(b);
    bodyPoses_[b] = body.getBodyTransform(state);
    bodyVelocities_[b] = body.getBodyVelocity(state);
  }
  std::lock_guard<std::mutex> lock(data_.poseMutex);
  for (const ContactGroup& group : data_.groups) {
    const ContactShape& shape = data_.shapes[group.shape];
    const SimTK::Transform& pose =
        shape.body == SimTK::GroundIndex ? shape.pose : bodyPoses_[shape.body];
    const double reach = group.reach + shape.boundingRadius;
    if ((bodyPoses_[group.body].p() - pose.p()).normSqr() > reach * reach) continue;
    for (int i = group.first; i < group.first + group.count; ++i)
      applyPair(data_.pairs[i], pose, bodyForces);
  }
}

}  // namespace relact::internal
