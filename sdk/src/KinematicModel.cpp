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

bool isMoving(JointType type) {
  return type != JointType::Fixed;
}

std::string jointLabel(const KinematicJoint& j, std::size_t index) {
  return "joint " + std::to_string(index) + (j.name.empty() ? "" : " '" + j.name + "'");
}

/// The motion of a joint at coordinate q, in the joint's frame.
Eigen::Isometry3d jointMotion(const KinematicJoint& j, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  switch (j.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      m.translation() = q * j.axis;
      break;
    case JointType::Fixed:
      break;
  }
  return m;
}

}  // namespace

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
    if (!isMoving(j.type)) {
      j.qIndex = -1;
      continue;
    }
    double norm = j.axis.norm();
    if (!(norm > 1e-12))
      throw std::invalid_argument("KinematicModel: " + jointLabel(j, i) + " has a zero axis");
    j.axis /= norm;
    j.qIndex = dof_++;
    jointNames_.push_back(j.name);
    const bool unbounded = j.type == JointType::Continuous;
    const double inf = std::numeric_limits<double>::infinity();
    lower.push_back(unbounded ? -inf : j.lower);
    upper.push_back(unbounded ? inf : j.upper);
    velocity.push_back(j.velocity);
    effort.push_back(j.effort);
  }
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
  // Links are ordered parent before child, so one pass in link order is enough.
  for (std::size_t l = 1; l < links_.size(); ++l) {
    const int ji = jointOfChild_[l];
    const KinematicJoint& j = joints_[ji];
    const Eigen::Isometry3d jointFrame = data.linkPose[j.parentLink] * j.origin;
    data.jointAxisWorld[ji] = jointFrame.linear() * j.axis;
    data.jointOriginWorld[ji] = jointFrame.translation();
    data.linkPose[l] = j.qIndex >= 0 ? jointFrame * jointMotion(j, q[j.qIndex]) : jointFrame;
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
  const Eigen::Vector3d p = data.linkPose[link] * pointInLink;
  for (int l = link; l > 0;) {
    const int ji = jointOfChild_[l];
    const KinematicJoint& j = joints_[ji];
    if (j.qIndex >= 0) {
      const Eigen::Vector3d& axis = data.jointAxisWorld[ji];
      if (j.type == JointType::Prismatic)
        J.col(j.qIndex) = axis;
      else
        J.col(j.qIndex) = axis.cross(p - data.jointOriginWorld[ji]);
    }
    l = j.parentLink;
  }
}

void KinematicModel::framePositionJacobian(const KinematicData& data, int frame,
                                           Eigen::Ref<Eigen::MatrixXd> J) const {
  const KinematicFrame& f = frames_.at(frame);
  pointJacobian(data, f.link, f.offset.translation(), J);
}

double KinematicModel::distance(const KinematicData& data, int body, const ObjectInfo& object,
                                Eigen::Ref<Eigen::VectorXd> gradient) const {
  const CollisionBody& c = collision_.at(body);
  const Eigen::Isometry3d& pose = data.linkPose[c.link];
  const geometry::SegmentDistance s =
      geometry::segmentToShape(pose * c.a, pose * c.b, object.shape, object.pose);
  // The distance is a minimum over the segment: its gradient is that of the closest point
  // (envelope theorem), moved by the joints through the point Jacobian.
  const Eigen::Vector3d pointInLink = c.a + s.t * (c.b - c.a);
  const Eigen::Vector3d p = pose * pointInLink;
  gradient.setZero();
  for (int l = c.link; l > 0;) {
    const int ji = jointOfChild_[l];
    const KinematicJoint& j = joints_[ji];
    if (j.qIndex >= 0) {
      const Eigen::Vector3d& axis = data.jointAxisWorld[ji];
      const Eigen::Vector3d v =
          j.type == JointType::Prismatic ? axis : axis.cross(p - data.jointOriginWorld[ji]);
      gradient[j.qIndex] = s.normal.dot(v);
    }
    l = j.parentLink;
  }
  return s.distance - c.radius;
}

}  // namespace relact
