#pragma once
// Kinematics for planners, Pinocchio-style: an immutable KinematicModel (built once from the
// URDF by the kernel) and a preallocated KinematicData workspace per thread.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "relact/Shapes.h"

namespace relact {

/// Planar: translation in the plane normal to `axis` and rotation about it, three coordinates
/// (x, y, yaw) in that order; the plane's x and y are planarAxes(axis). Floating: the free base,
/// at most one, on the root link; its pose is state (KinematicData::floatingBase), not in q.
enum class JointType { Revolute, Continuous, Prismatic, Fixed, Planar, Floating };

/// One joint of the kinematic tree. The child link's frame is
/// parentLinkFrame * origin * motion(axis, q[qIndex]). A mimic joint (URDF <mimic>) has no
/// coordinate of its own: it moves by multiplier * q[leader's qIndex] + offset.
struct KinematicJoint {
  std::string name;
  JointType type = JointType::Fixed;
  int parentLink = -1;  ///< index into links; -1 for the root
  int childLink = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  int qIndex = -1;  ///< -1 for fixed and floating joints; the first of three for planar
  double lower = 0, upper = 0, velocity = 0, effort = 0;
  int mimic = -1;  ///< index (into joints) of the joint this one mimics, -1 if none
  double multiplier = 1.0, offset = 0.0;
};

/// Columns: the in-plane x and y directions of a planar joint with normal `axis`, then the
/// axis itself (x, y of the joint frame when the axis is its z).
Eigen::Matrix3d planarAxes(const Eigen::Vector3d& axis);

/// A collision primitive attached to a link: a sphere (a == b) or a capsule from a to b,
/// both points in the link frame.
struct CollisionBody {
  int link = -1;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// A visual element of a link as the URDF gives it, for viewers: a primitive shape, or a mesh
/// file (resolved path; empty when the URDF's name could not be resolved) with its scale.
struct LinkVisual {
  int link = -1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the link frame
  bool isMesh = false;
  Shape shape;               ///< when !isMesh
  std::string meshFile;      ///< when isMesh
  std::string meshFileAsWritten;
  Eigen::Vector3d meshScale = Eigen::Vector3d::Ones();
};

/// A named point on a link (a link's origin, or an alias like `endeff` from the scenario).
struct KinematicFrame {
  std::string name;
  int link = -1;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
};

struct KinematicData;

/// Where a collision body is closest to an object: the signed distance (negative when
/// penetrating), the closest point of the body's segment (world) and the unit normal there.
struct BodyDistance {
  double distance = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

class KinematicModel {
 public:
  /// Links are ordered so that a joint's parent link comes before its child link;
  /// link 0 is the root, fixed to the world at `basePose`.
  KinematicModel(std::vector<std::string> links, std::vector<KinematicJoint> joints,
                 std::vector<CollisionBody> collision, Eigen::Isometry3d basePose);

  int dof() const { return dof_; }
  const std::vector<std::string>& linkNames() const { return links_; }
  const std::vector<KinematicJoint>& joints() const { return joints_; }
  /// Names of the moving joints, in q order.
  const std::vector<std::string>& jointNames() const { return jointNames_; }
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  const Eigen::VectorXd& velocityLimits() const { return velocity_; }
  const Eigen::VectorXd& effortLimits() const { return effort_; }
  const std::vector<CollisionBody>& collisionBodies() const { return collision_; }
  const Eigen::Isometry3d& basePose() const { return base_; }
  /// The link moved by the floating joint (the robot's free base), -1 for a fixed-base robot.
  int floatingLink() const { return floatingLink_; }
  /// Whether some coordinate of q moves the link (false for links rigidly on the base).
  bool linkMoves(int link) const;

  /// The URDF's visual elements (the planners ignore them; viewers draw them).
  const std::vector<LinkVisual>& visuals() const { return visuals_; }
  void setVisuals(std::vector<LinkVisual> visuals) { visuals_ = std::move(visuals); }

  /// Adds a named frame (alias) on a link; returns its id. Link names are frames already.
  int addFrame(const std::string& name, int link, const Eigen::Isometry3d& offset);
  /// Frame id of a link name or alias, -1 if unknown.
  int frameId(const std::string& name) const;
  const KinematicFrame& frame(int id) const { return frames_.at(id); }
  int frameCount() const { return static_cast<int>(frames_.size()); }

  KinematicData createData() const;

  /// Fills data.linkPose (world frame) for configuration q (size dof()).
  void forwardKinematics(const Eigen::VectorXd& q, KinematicData& data) const;
  /// World pose of a frame after forwardKinematics.
  Eigen::Isometry3d framePose(const KinematicData& data, int frame) const;
  /// 3 x dof Jacobian of the world position of `pointInLink` (link coordinates) on `link`.
  void pointJacobian(const KinematicData& data, int link, const Eigen::Vector3d& pointInLink,
                     Eigen::Ref<Eigen::MatrixXd> J) const;
  /// 3 x dof position Jacobian of a frame's origin.
  void framePositionJacobian(const KinematicData& data, int frame,
                             Eigen::Ref<Eigen::MatrixXd> J) const;

  /// Signed distance between collision body `body` and `object` (negative when penetrating),
  /// and its gradient with respect to q (size dof()).
  double distance(const KinematicData& data, int body, const ObjectInfo& object,
                  Eigen::Ref<Eigen::VectorXd> gradient) const;
  /// The same distance without its gradient, with where it is: planners that need the gradient
  /// of only some pairs (the active constraints) ask distanceGradient for those.
  BodyDistance bodyDistance(const KinematicData& data, int body, const ObjectInfo& object) const;
  /// Gradient with respect to q (size dof()) of a bodyDistance measured in the same `data`.
  void distanceGradient(const KinematicData& data, int body, const BodyDistance& closest,
                        Eigen::Ref<Eigen::VectorXd> gradient) const;

 private:
  std::vector<std::string> links_;
  std::vector<KinematicJoint> joints_;
  std::vector<int> jointOfChild_;  ///< joint index whose child is link i, -1 for the root
  /// Per joint, for forwardKinematics: whether its origin has no rotation, and the coordinate
  /// axis (0..2) its axis is along (-1 when none), with the axis' sign.
  std::vector<char> originRotates_;
  std::vector<int> unitAxis_;
  std::vector<double> unitAxisSign_;
  std::vector<CollisionBody> collision_;
  std::vector<KinematicFrame> frames_;
  std::vector<LinkVisual> visuals_;
  std::vector<std::string> jointNames_;
  Eigen::VectorXd lower_, upper_, velocity_, effort_;
  Eigen::Isometry3d base_;
  int floatingLink_ = -1;
  int dof_ = 0;

  void assignCoordinates(std::vector<double>& lower, std::vector<double>& upper,
                         std::vector<double>& velocity, std::vector<double>& effort);
  /// Calls visit(qIndex, dp/dq) for every coordinate that moves world point p on `link`.
  template <class Visit>
  void visitChain(const KinematicData& data, int link, const Eigen::Vector3d& p,
                  Visit&& visit) const;
};

/// Workspace for one thread: create once with KinematicModel::createData(), reuse.
struct KinematicData {
  /// World pose of KinematicModel::floatingLink(), for a floating-base robot: set it from
  /// RobotState::basePose before forwardKinematics (createData puts it at the zero pose).
  Eigen::Isometry3d floatingBase = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;
  std::vector<Eigen::Isometry3d> linkPose;       ///< world pose of each link
  std::vector<Eigen::Vector3d> jointAxisWorld;   ///< per joint, world axis
  std::vector<Eigen::Vector3d> jointOriginWorld; ///< per joint, world position of its frame
};

}  // namespace relact
