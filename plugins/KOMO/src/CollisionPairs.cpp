#include "komo/CollisionPairs.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relact::komo {

const ObjectInfo* findObject(const std::vector<ObjectInfo>& objects, const std::string& name) {
  for (const ObjectInfo& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

std::string objectNames(const std::vector<ObjectInfo>& objects) {
  std::string out;
  for (const ObjectInfo& o : objects) out += (out.empty() ? "" : ", ") + o.name;
  return out.empty() ? "none" : out;
}

namespace {

int jointOfChild(const KinematicModel& model, int link) {
  const auto& joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].childLink == link) return static_cast<int>(j);
  return -1;
}

/// The largest change of a joint's value from `value` within [lower, upper] (infinite when a
/// limit is).
double largestChange(double value, double lower, double upper) {
  return std::max(upper - value, value - lower);
}

/// How far the joint moves world point p at most (the joint's frame as in data).
double jointMotionBound(const KinematicModel& model, const KinematicData& data, int ji,
                        const Eigen::Vector3d& p, bool withinLimits) {
  const KinematicJoint& j = model.joints()[ji];
  const double inf = std::numeric_limits<double>::infinity();
  if (j.qIndex < 0) return 0.0;  // fixed, or the floating base, which the plan does not move
  const double multiplier = j.mimic >= 0 ? std::abs(j.multiplier) : 1.0;
  const double change =
      withinLimits ? multiplier * largestChange(data.q[j.qIndex], model.lowerLimits()[j.qIndex],
                                                model.upperLimits()[j.qIndex])
                   : inf;
  switch (j.type) {
    case JointType::Revolute:
    case JointType::Continuous: {
      const Eigen::Vector3d& u = data.jointAxisWorld[ji];
      const Eigen::Vector3d r = p - data.jointOriginWorld[ji];
      const double radius = (r - r.dot(u) * u).norm();
      // A rotation by at most `change` moves p along a chord of its circle.
      return 2 * radius * std::sin(std::min(change, M_PI) / 2);
    }
    case JointType::Prismatic:
      return change;
    case JointType::Planar:
      return inf;
    case JointType::Fixed:
    case JointType::Floating:
      break;
  }
  return 0.0;
}

/// Sum over the joints that move `link` of their bounds: with the joints' axes placed as in
/// data, any motion is a product of one motion per joint, and each adds at most its own bound
/// for p to the displacement.
double pointMotionBound(const KinematicModel& model, const KinematicData& data, int link,
                        const Eigen::Vector3d& p, bool withinLimits) {
  double bound = 0;
  for (int l = link; l > 0;) {
    const int ji = jointOfChild(model, l);
    if (ji < 0) break;
    bound += jointMotionBound(model, data, ji, p, withinLimits);
    l = model.joints()[ji].parentLink;
  }
  return bound;
}

/// motionRates for one point: walks from the link to the root, growing the chain's length. A
/// mimic joint adds to its leader's coordinate.
void addPointRates(const KinematicModel& model, const KinematicData& data, int link,
                   const Eigen::Vector3d& p, Eigen::VectorXd& rates) {
  const double inf = std::numeric_limits<double>::infinity();
  double chain = 0;  // length of a path of fixed segments from the current joint to p
  Eigen::Vector3d from = p;
  for (int l = link; l > 0;) {
    const int ji = jointOfChild(model, l);
    if (ji < 0) break;
    const KinematicJoint& j = model.joints()[ji];
    l = j.parentLink;
    chain += (from - data.jointOriginWorld[ji]).norm();
    from = data.jointOriginWorld[ji];
    if (j.qIndex < 0) continue;
    const double multiplier = j.mimic >= 0 ? std::abs(j.multiplier) : 1.0;
    double rate = 0;
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        rate = chain;
        break;
      case JointType::Prismatic:
        rate = 1.0;
        // The joints further up see p up to the joint's stroke further away.
        chain += multiplier * (model.upperLimits()[j.qIndex] - model.lowerLimits()[j.qIndex]);
        break;
      case JointType::Planar:
        rates[j.qIndex] += 1.0;
        rates[j.qIndex + 1] += 1.0;
        rates[j.qIndex + 2] += chain;
        chain = inf;
        continue;
      case JointType::Fixed:
      case JointType::Floating:
        continue;
    }
    rates[j.qIndex] += multiplier * rate;
  }
}

}  // namespace

Eigen::VectorXd motionRates(const KinematicModel& model, const KinematicData& data, int body) {
  const CollisionBody& c = model.collisionBodies().at(body);
  Eigen::VectorXd atA = Eigen::VectorXd::Zero(model.dof()), atB = atA;
  const Eigen::Isometry3d& pose = data.linkPose[c.link];
  addPointRates(model, data, c.link, pose * c.a, atA);
  addPointRates(model, data, c.link, pose * c.b, atB);
  // A point of the segment moves by an affine combination of its ends' motions.
  return atA.cwiseMax(atB);
}

std::vector<ObjectInfo> collisionObjects(const Specs& specs, const std::vector<ObjectInfo>& world) {
  if (!specs.collision) return {};
  const CollisionConstraint& c = *specs.collision;
  std::vector<ObjectInfo> out;
  if (c.objects.empty()) {  // every object the world collides with; markers (collide: false) not
    for (const ObjectInfo& o : world)
      if (o.collide) out.push_back(o);
    return out;
  }
  for (std::size_t i = 0; i < c.objects.size(); ++i) {
    const ObjectInfo* o = findObject(world, c.objects[i]);
    if (!o)
      throw SpecsError(
          specs.file, c.line, "constraints.objects[" + std::to_string(i) + "]",
          "no world object '" + c.objects[i] + "' (objects: " + objectNames(world) + ")");
    out.push_back(*o);
  }
  return out;
}

double motionBound(const KinematicModel& model, const KinematicData& data, int body,
                   bool withinLimits) {
  const CollisionBody& c = model.collisionBodies().at(body);
  const Eigen::Isometry3d& pose = data.linkPose[c.link];
  // The displacement of a point of the segment is affine in its parameter, so its largest norm
  // is at an end.
  return std::max(pointMotionBound(model, data, c.link, pose * c.a, withinLimits),
                  pointMotionBound(model, data, c.link, pose * c.b, withinLimits));
}

CollisionPairs collisionPairs(const KinematicModel& model, const KinematicData& start,
                              const std::vector<ObjectInfo>& objects, double margin,
                              bool withinLimits) {
  CollisionPairs out;
  Eigen::VectorXd gradient(model.dof());
  for (std::size_t b = 0; b < model.collisionBodies().size(); ++b) {
    if (!model.linkMoves(model.collisionBodies()[b].link)) continue;
    const int body = static_cast<int>(b);
    const double reach = motionBound(model, start, body, withinLimits);
    for (std::size_t o = 0; o < objects.size(); ++o) {
      const CollisionPair pair{body, static_cast<int>(o)};
      const double distance = model.distance(start, body, objects[o], gradient);
      if (distance + reach < margin)
        out.unmovable.push_back({pair, distance, reach});
      else
        out.constrained.push_back(pair);
    }
  }
  return out;
}

}  // namespace relact::komo
