// Forward kinematics, geometric Jacobians and collision distances for planners.
// forwardKinematics, the Jacobians and distance() do not allocate: KOMO calls them
// T x iterations times per solve.
#include "relact/KinematicModel.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "GeometryDistance.h"

namespace relact {

namespace {

bool hasCoordinate(JointType type) {
  return type != JointType::Fixed && type != JointType::Floating;
}

bool isSingleCoordinate(JointType type) {
  return type == JointType::Revolute || type == JointType::Continuous ||
         type == JointType::Prismatic;
}

std::string jointLabel(const KinematicJoint& j, std::size_t index) {
  return "joint " + std::to_string(index) + (j.name.empty() ? "" : " '" + j.name + "'");
}

/// The motion of a joint at configuration q, in the joint's frame.
Eigen::Isometry3d jointMotion(const KinematicJoint& j, const Eigen::VectorXd& q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.qIndex < 0) return m;
  const double value = j.mimic >= 0 ? j.multiplier * q[j.qIndex] + j.offset : q[j.qIndex];
  switch (j.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      m.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      m.translation() = value * j.axis;
      break;
    case JointType::Planar: {
      const Eigen::Matrix3d P = planarAxes(j.axis);
      m.translation() = q[j.qIndex] * P.col(0) + q[j.qIndex + 1] * P.col(1);
      m.linear() = Eigen::AngleAxisd(q[j.qIndex + 2], j.axis).toRotationMatrix();
      break;
    }
    case JointType::Fixed:
    case JointType::Floating:
      break;
  }
  return m;
}

/// Rotation by `angle` about the unit vector `u` (Rodrigues' formula; AngleAxisd's costs more).
Eigen::Matrix3d axisRotation(const Eigen::Vector3d& u, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), v = 1.0 - c;
  Eigen::Matrix3d R;
  R << c + v * u.x() * u.x(), v * u.x() * u.y() - s * u.z(), v * u.x() * u.z() + s * u.y(),
      v * u.x() * u.y() + s * u.z(), c + v * u.y() * u.y(), v * u.y() * u.z() - s * u.x(),
      v * u.x() * u.z() - s * u.y(), v * u.y() * u.z() + s * u.x(), c + v * u.z() * u.z();
  return R;
}

/// out = R * (rotation by `angle` about coordinate axis k): two columns turn in their plane,
/// the axis' column stays.
void rotateAboutCoordinateAxis(const Eigen::Matrix3d& R, int k, double angle,
                               Eigen::Ref<Eigen::Matrix3d> out) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double c = std::cos(angle), s = std::sin(angle);
  out.col(i) = c * R.col(i) + s * R.col(j);
  out.col(j) = c * R.col(j) - s * R.col(i);
  out.col(k) = R.col(k);
}

}  // namespace

Eigen::Matrix3d planarAxes(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d n = axis.normalized();
  // The joint frame's x projected into the plane (its y if x is nearly the normal).
  const Eigen::Vector3d seed = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                     : Eigen::Vector3d::UnitY();
  Eigen::Matrix3d P;
  P.col(0) = (seed - seed.dot(n) * n).normalized();
  P.col(1) = n.cross(P.col(0));
  P.col(2) = n;
  return P;
}

KinematicModel::KinematicModel(std::vector<std::string> links, std::vector<KinematicJoint> joints,
                               std::vector<CollisionBody> collision, Eigen::Isometry3d basePose)
    : links_(std::move(links)),
      joints_(std::move(joints)),
      collision_(std::move(collision)),
      base_(basePose) {
  const int linkCount = static_cast<int>(links_.size());
  if (linkCount == 0) throw std::invalid_argument("KinematicModel: no links");
  jointOfChild_.assign(linkCount, -1);
  std::vector<double> lower, upper, velocity, effort;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    KinematicJoint& j = joints_[i];
    if (j.childLink <= 0 || j.childLink >= linkCount)
      throw std::invalid_argument("KinematicModel: " + jointLabel(j, i) +
                                  " has no valid child link (the root, link 0, has no joint)");
    if (j.parentLink < 0 || j.parentLink >= j.childLink)
      throw std::invalid_argument("KinematicModel: " + jointLabel(j, i) +
                                  ": links must be ordered parent before child");
    if (jointOfChild_[j.childLink] != -1)
      throw std::invalid_argument("KinematicModel: link '" + links_[j.childLink] +
                                  "' is the child of two joints");
    jointOfChild_[j.childLink] = static_cast<int>(i);
    if (j.type == JointType::Floating) {
      if (j.parentLink != 0 || floatingLink_ >= 0)
        throw std::invalid_argument("KinematicModel: " + jointLabel(j, i) +
                                    ": a floating joint must attach the root link, and only one");
      floatingLink_ = j.childLink;
    }
    if (!hasCoordinate(j.type)) continue;
    const double norm = j.axis.norm();
    if (!(norm > 1e-12))
      throw std::invalid_argument("KinematicModel: " + jointLabel(j, i) + " has a zero axis");
    j.axis /= norm;
  }
  assignCoordinates(lower, upper, velocity, effort);
  for (int l = 1; l < linkCount; ++l)
    if (jointOfChild_[l] == -1)
      throw std::invalid_argument("KinematicModel: link '" + links_[l] +
                                  "' is not attached by any joint");
  for (const CollisionBody& c : collision_)
    if (c.link < 0 || c.link >= linkCount || c.radius < 0)
      throw std::invalid_argument("KinematicModel: collision body on invalid link or radius");
  auto toVector = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  lower_ = toVector(lower);
  upper_ = toVector(upper);
  velocity_ = toVector(velocity);
  effort_ = toVector(effort);
  for (int l = 0; l < linkCount; ++l) addFrame(links_[l], l, Eigen::Isometry3d::Identity());
  for (const KinematicJoint& j : joints_) {
    originRotates_.push_back(!j.origin.linear().isIdentity(0.0));
    int unit = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(j.axis[k]) == 1.0) unit = k;
    unitAxis_.push_back(unit);
    unitAxisSign_.push_back(unit >= 0 && j.axis[unit] < 0 ? -1.0 : 1.0);
  }
}

void KinematicModel::assignCoordinates(std::vector<double>& lower, std::vector<double>& upper,
                                       std::vector<double>& velocity,
                                       std::vector<double>& effort) {
  const double inf = std::numeric_limits<double>::infinity();
  auto add = [&](const std::string& name, double lo, double hi, const KinematicJoint& j) {
    jointNames_.push_back(name);
    lower.push_back(lo);
    upper.push_back(hi);
    velocity.push_back(j.velocity);
    effort.push_back(j.effort);
  };
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    KinematicJoint& j = joints_[i];
    j.qIndex = -1;
    if (!hasCoordinate(j.type) || j.mimic >= 0) continue;
    j.qIndex = dof_;
    if (j.type == JointType::Planar) {
      for (const char* c : {"_x", "_y", "_yaw"}) add(j.name + c, -inf, inf, j);
      dof_ += 3;
      continue;
    }
    const bool unbounded = j.type == JointType::Continuous;
    add(j.name, unbounded ? -inf : j.lower, unbounded ? inf : j.upper, j);
    ++dof_;
  }
  // Mimic joints share their leader's coordinate.
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    KinematicJoint& j = joints_[i];
    if (j.mimic < 0) continue;
    if (j.mimic >= static_cast<int>(joints_.size()) || j.mimic == static_cast<int>(i) ||
        !isSingleCoordinate(j.type) || !isSingleCoordinate(joints_[j.mimic].type) ||
        joints_[j.mimic].mimic >= 0)
      throw std::invalid_argument("KinematicModel: " + jointLabel(j, i) +
                                  ": a mimic joint and its leader must be revolute, continuous "
                                  "or prismatic, and the leader no mimic itself");
    j.qIndex = joints_[j.mimic].qIndex;
  }
}

bool KinematicModel::linkMoves(int link) const {
  for (int l = link; l > 0; l = joints_[jointOfChild_[l]].parentLink)
    if (joints_[jointOfChild_[l]].qIndex >= 0) return true;
  return false;
}

int KinematicModel::addFrame(const std::string& name, int link, const Eigen::Isometry3d& offset) {
  if (link < 0 || link >= static_cast<int>(links_.size()))
    throw std::invalid_argument("KinematicModel::addFrame: frame '" + name + "' on unknown link " +
                                std::to_string(link));
  if (frameId(name) != -1)
    throw std::invalid_argument("KinematicModel::addFrame: frame '" + name + "' exists already");
  frames_.push_back({name, link, offset});
  return static_cast<int>(frames_.size()) - 1;
}

int KinematicModel::frameId(const std::string& name) const {
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].name == name) return static_cast<int>(i);
  return -1;
}

KinematicData KinematicModel::createData() const {
  KinematicData d;
  d.q = Eigen::VectorXd::Zero(dof_);
  d.linkPose.assign(links_.size(), base_);
  if (floatingLink_ >= 0) d.floatingBase = base_ * joints_[jointOfChild_[floatingLink_]].origin;
  d.jointAxisWorld.assign(joints_.size(), Eigen::Vector3d::UnitZ());
  d.jointOriginWorld.assign(joints_.size(), Eigen::Vector3d::Zero());
  return d;
}

void KinematicModel::forwardKinematics(const Eigen::VectorXd& q, KinematicData& data) const {
  if (q.size() != dof_)
    throw std::invalid_argument("KinematicModel::forwardKinematics: q has size " +
                                std::to_string(q.size()) + ", expected " + std::to_string(dof_));
  data.q = q;
  data.linkPose[0] = base_;
  // Links are ordered parent before child, so one pass in link order is enough. Rotations and
  // translations are multiplied as fixed-size 3 x 3 and 3 x 1 blocks: Eigen's product of two
  // Isometry3d is an out-of-line 4 x 4 product, several times the cost at this size.
  for (std::size_t l = 1; l < links_.size(); ++l) {
    const int ji = jointOfChild_[l];
    const KinematicJoint& j = joints_[ji];
    const Eigen::Isometry3d& parent = data.linkPose[j.parentLink];
    const Eigen::Matrix3d frameRotation =
        originRotates_[ji] ? Eigen::Matrix3d(parent.linear() * j.origin.linear())
                           : Eigen::Matrix3d(parent.linear());
    const Eigen::Vector3d frameOrigin =
        parent.linear() * j.origin.translation() + parent.translation();
    data.jointAxisWorld[ji] = frameRotation * j.axis;
    data.jointOriginWorld[ji] = frameOrigin;
    Eigen::Isometry3d& child = data.linkPose[l];
    if (j.qIndex < 0) {
      if (j.type == JointType::Floating) {
        child = data.floatingBase;
        continue;
      }
      child.linear() = frameRotation;
      child.translation() = frameOrigin;
      continue;
    }
    const double value = j.mimic >= 0 ? j.multiplier * q[j.qIndex] + j.offset : q[j.qIndex];
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        if (unitAxis_[ji] >= 0)
          rotateAboutCoordinateAxis(frameRotation, unitAxis_[ji], unitAxisSign_[ji] * value,
                                    child.linear());
        else
          child.linear() = frameRotation * axisRotation(j.axis, value);
        child.translation() = frameOrigin;
        break;
      case JointType::Prismatic:
        child.linear() = frameRotation;
        child.translation() = frameOrigin + value * data.jointAxisWorld[ji];
        break;
      default: {
        const Eigen::Isometry3d m = jointMotion(j, q);
        child.linear() = frameRotation * m.linear();
        child.translation() = frameRotation * m.translation() + frameOrigin;
        // A planar joint turns about the child's origin, which its translation moved.
        data.jointOriginWorld[ji] = child.translation();
        break;
      }
    }
  }
}

template <class Visit>
void KinematicModel::visitChain(const KinematicData& data, int link, const Eigen::Vector3d& p,
                                Visit&& visit) const {
  for (int l = link; l > 0;) {
    const int ji = jointOfChild_[l];
    const KinematicJoint& j = joints_[ji];
    l = j.parentLink;
    if (j.qIndex < 0) continue;
    const Eigen::Vector3d& axis = data.jointAxisWorld[ji];
    const double m = j.mimic >= 0 ? j.multiplier : 1.0;
    switch (j.type) {
      case JointType::Prismatic:
        visit(j.qIndex, m * axis);
        break;
      case JointType::Planar: {
        const Eigen::Matrix3d R =
            data.linkPose[j.parentLink].linear() * j.origin.linear() * planarAxes(j.axis);
        visit(j.qIndex, R.col(0));
        visit(j.qIndex + 1, R.col(1));
        visit(j.qIndex + 2, axis.cross(p - data.jointOriginWorld[ji]));
        break;
      }
      default:
        visit(j.qIndex, m * axis.cross(p - data.jointOriginWorld[ji]));
        break;
    }
  }
}

Eigen::Isometry3d KinematicModel::framePose(const KinematicData& data, int frame) const {
  const KinematicFrame& f = frames_.at(frame);
  return data.linkPose[f.link] * f.offset;
}

void KinematicModel::pointJacobian(const KinematicData& data, int link,
                                   const Eigen::Vector3d& pointInLink,
                                   Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  visitChain(data, link, data.linkPose[link] * pointInLink,
             [&J](int i, const Eigen::Vector3d& v) { J.col(i) += v; });
}

void KinematicModel::framePositionJacobian(const KinematicData& data, int frame,
                                           Eigen::Ref<Eigen::MatrixXd> J) const {
  const KinematicFrame& f = frames_.at(frame);
  pointJacobian(data, f.link, f.offset.translation(), J);
}

double KinematicModel::distance(const KinematicData& data, int body, const ObjectInfo& object,
                                Eigen::Ref<Eigen::VectorXd> gradient) const {
  const BodyDistance closest = bodyDistance(data, body, object);
  distanceGradient(data, body, closest, gradient);
  return closest.distance;
}

BodyDistance KinematicModel::bodyDistance(const KinematicData& data, int body,
                                          const ObjectInfo& object) const {
  const CollisionBody& c = collision_.at(body);
  const Eigen::Isometry3d& pose = data.linkPose[c.link];
  const Eigen::Vector3d a = pose * c.a, b = pose * c.b;
  const geometry::SegmentDistance s = geometry::segmentToShape(a, b, object.shape, object.pose);
  return {s.distance - c.radius, a + s.t * (b - a), s.normal};
}

void KinematicModel::distanceGradient(const KinematicData& data, int body,
                                      const BodyDistance& closest,
                                      Eigen::Ref<Eigen::VectorXd> gradient) const {
  // The distance is a minimum over the segment: its gradient is that of the closest point
  // (envelope theorem), moved by the joints through the point Jacobian.
  gradient.setZero();
  const Eigen::Vector3d& n = closest.normal;
  visitChain(data, collision_.at(body).link, closest.point,
             [&](int i, const Eigen::Vector3d& v) { gradient[i] += n.dot(v); });
}

}  // namespace relact
