#include "world/ContactForce.h"

#include <algorithm>
#include <cmath>

namespace relact::internal {
namespace {

/// Below this sliding speed friction is viscous (regularised Coulomb), so resting contact
/// needs no stick-slip state.
constexpr double kFrictionTransitionSpeed = 0.01;  // m/s

SimTK::Vec3 boxNormal(const SimTK::Vec3& p, const SimTK::Vec3& half, double& distance) {
  SimTK::Vec3 q;
  for (int i = 0; i < 3; ++i) q[i] = std::abs(p[i]) - half[i];
  if (q[0] > 0 || q[1] > 0 || q[2] > 0) {
    SimTK::Vec3 closest;
    for (int i = 0; i < 3; ++i) closest[i] = std::clamp(p[i], -half[i], half[i]);
    const SimTK::Vec3 d = p - closest;
    distance = d.norm();
    return d / distance;
  }
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (q[i] > q[axis]) axis = i;
  distance = q[axis];
  SimTK::Vec3 n(0);
  n[axis] = p[axis] >= 0 ? 1 : -1;
  return n;
}

SimTK::Vec3 cylinderNormal(const SimTK::Vec3& p, double radius, double halfLength,
                           double& distance) {
  const double rho = std::hypot(p[0], p[1]);
  const SimTK::Vec3 radial =
      rho > 1e-12 ? SimTK::Vec3(p[0] / rho, p[1] / rho, 0) : SimTK::Vec3(1, 0, 0);
  const SimTK::Vec3 axial(0, 0, p[2] >= 0 ? 1 : -1);
  const double dr = rho - radius, dz = std::abs(p[2]) - halfLength;
  if (dr > 0 && dz > 0) {  // beyond the rim
    distance = std::hypot(dr, dz);
    return (dr * radial + dz * axial) / distance;
  }
  distance = std::max(dr, dz);
  return dr > dz ? radial : axial;
}

SimTK::Vec3 sphereNormal(const SimTK::Vec3& p, double radius, double& distance) {
  const double r = p.norm();
  distance = r - radius;
  return r > 1e-12 ? p / r : SimTK::Vec3(0, 0, 1);
}

}  // namespace

double signedDistance(const relact::Shape& shape, const SimTK::Vec3& p, SimTK::Vec3& normal) {
  double distance = 0;
  switch (shape.type) {
    case relact::ShapeType::Box:
      normal =
          boxNormal(p, SimTK::Vec3(shape.size.x(), shape.size.y(), shape.size.z()) / 2, distance);
      break;
    case relact::ShapeType::Sphere:
      normal = sphereNormal(p, shape.radius, distance);
      break;
    case relact::ShapeType::Cylinder:
      normal = cylinderNormal(p, shape.radius, shape.length / 2, distance);
      break;
    case relact::ShapeType::Capsule: {
      const double h = shape.length / 2;
      const SimTK::Vec3 axisPoint(0, 0, std::clamp(p[2], -h, h));
      normal = sphereNormal(p - axisPoint, shape.radius, distance);
      break;
    }
  }
  return distance;
}

double boundingRadius(const relact::Shape& shape) {
  switch (shape.type) {
    case relact::ShapeType::Box:
      return shape.size.norm() / 2;
    case relact::ShapeType::Sphere:
      return shape.radius;
    case relact::ShapeType::Cylinder:
      return std::hypot(shape.radius, shape.length / 2);
    case relact::ShapeType::Capsule:
      return shape.radius + shape.length / 2;
  }
  return 0;
}

ContactForce::ContactForce(const SimTK::SimbodyMatterSubsystem& matter, const ContactData& data)
    : matter_(matter), data_(data) {}

void ContactForce::record(const std::string& a, const std::string& b, double depth) const {
  for (relact::ContactInfo& c : data_.touching) {
    if (c.bodyA == a && c.bodyB == b) {
      c.depth = std::max(c.depth, depth);
      return;
    }
  }
  data_.touching.push_back({a, b, depth});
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
  SimTK::Vec3 localNormal;
  const double depth = sphere.radius - signedDistance(shape.shape, local, localNormal);
  if (depth <= 0) return;
  const SimTK::Vec3 normal = shapePose.R() * localNormal;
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
  record(sphere.owner, shape.name, depth);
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
