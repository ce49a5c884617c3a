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

void ContactForce::applyPair(const SimTK::State& state, const ContactPair& pair,
                             const SimTK::Transform& shapePose,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
  const ContactSphere& sphere = data_.spheres[pair.sphere];
  const ContactShape& shape = data_.shapes[pair.shape];
  const SimTK::Vec3 center = bodyPoses_[sphere.body] * sphere.center;
  const SimTK::Vec3 local = ~shapePose * center;
  if (local.normSqr() > SimTK::square(shape.boundingRadius + sphere.radius)) return;
  const SimTK::MobilizedBody& sphereBody = matter_.getMobilizedBody(sphere.body);
  const relact::ShapeDistance surface =
      relact::shapeDistanceLocal(shape.shape, Eigen::Vector3d(local[0], local[1], local[2]));
  const double depth = sphere.radius - surface.distance;
  if (depth <= 0) return;
  const SimTK::Vec3 normal =
      shapePose.R() * SimTK::Vec3(surface.normal.x(), surface.normal.y(), surface.normal.z());
  // Equal and opposite forces at one point on the shape's surface conserve momentum.
  const SimTK::Vec3 point = center - normal * (sphere.radius - depth);
  const SimTK::MobilizedBody& shapeBody = matter_.getMobilizedBody(shape.body);
  const SimTK::Vec3 onSphere = ~bodyPoses_[sphere.body] * point;
  const SimTK::Vec3 onShape = ~bodyPoses_[shape.body] * point;
  const SimTK::Vec3 velocity = sphereBody.findStationVelocityInGround(state, onSphere) -
                               shapeBody.findStationVelocityInGround(state, onShape);
  const double approach = -(~velocity * normal);
  const double normalForce = std::max(0.0, pair.stiffness * depth + pair.damping * approach);
  const SimTK::Vec3 slip = velocity - (~velocity * normal) * normal;
  const double maxFriction = data_.friction * normalForce;
  double frictionGain = std::min(maxFriction / kFrictionTransitionSpeed, pair.frictionDamping);
  if (frictionGain * slip.norm() > maxFriction) frictionGain = maxFriction / slip.norm();
  const SimTK::Vec3 force = normalForce * normal - frictionGain * slip;
  sphereBody.applyForceToBodyPoint(state, onSphere, force, bodyForces);
  shapeBody.applyForceToBodyPoint(state, onShape, -force, bodyForces);
  record(sphere.owner, shape.name, depth, point);
}

void ContactForce::calcForce(const SimTK::State& state,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  data_.touching.clear();
  if (data_.pairs.empty()) return;
  // Each body's pose once per evaluation: Simbody's per-call cache lookup costs more than the
  // sphere test it feeds.
  bodyPoses_.resize(matter_.getNumBodies());
  for (SimTK::MobilizedBodyIndex b(0); b < matter_.getNumBodies(); ++b)
    bodyPoses_[b] = matter_.getMobilizedBody(b).getBodyTransform(state);
  std::lock_guard<std::mutex> lock(data_.poseMutex);
  for (const ContactPair& pair : data_.pairs) {
    const ContactShape& shape = data_.shapes[pair.shape];
    const SimTK::Transform& pose =
        shape.body == SimTK::GroundIndex ? shape.pose : bodyPoses_[shape.body];
    applyPair(state, pair, pose, bodyForces);
  }
}

}  // namespace relact::internal
