#pragma once
// What an activity sees of the simulated world. Implemented inside the kernel (Simbody);
// every method is safe to call from any thread and returns a consistent snapshot.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "relact/KinematicModel.h"
#include "relact/Shapes.h"

namespace relact {

struct RobotState {
  double time = 0.0;     ///< simulation seconds
  Eigen::VectorXd q;     ///< joint positions, in KinematicModel::jointNames() order
  Eigen::VectorXd qdot;  ///< joint velocities
  Eigen::VectorXd tau;   ///< torques the joint driver applied in the last step
  /// World pose of the free base (KinematicModel::floatingLink()) of a floating-base robot; the
  /// root link's fixed pose otherwise. Put it in KinematicData::floatingBase for kinematics.
  Eigen::Isometry3d basePose = Eigen::Isometry3d::Identity();
  /// The free base's angular then linear velocity, world frame (zero for a fixed base).
  Eigen::Matrix<double, 6, 1> baseVelocity = Eigen::Matrix<double, 6, 1>::Zero();
};

/// A contact between a robot link and a world object (or two objects): bodyA is a robot link
/// or a free object, bodyB an object or "floor". One entry per pair, for its deepest point.
struct ContactInfo {
  std::string bodyA;
  std::string bodyB;
  double depth = 0.0;  ///< m, how far A reaches into B
  /// World point on B's surface where A reaches deepest (zero when the source does not say).
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// "lbr_iiwa_link_7 touches objA (4.2 mm deep)", for messages.
std::string describeContact(const ContactInfo& contact);

/// The contacts whose bodyA is one of the robot's links (KinematicModel::linkNames()), deepest
/// first, joined by "; " (at most `limit`, then "and N more"); empty when the robot touches
/// nothing. For motion errors that say what is in the way.
std::string describeRobotContacts(const std::vector<ContactInfo>& contacts,
                                  const std::vector<std::string>& linkNames,
                                  std::size_t limit = 3);

class Robot {
 public:
  virtual ~Robot() = default;
  virtual int dof() const = 0;
  /// Kinematic model of this robot (immutable, shared; make your own KinematicData).
  virtual const KinematicModel& model() const = 0;
  virtual RobotState state() const = 0;
  /// Reference for the joint driver (PD + gravity compensation, torque-limited).
  /// qdot may be empty (zero velocity reference).
  virtual void setReference(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) = 0;
  /// The current reference (q, qdot) of the joint driver.
  virtual std::pair<Eigen::VectorXd, Eigen::VectorXd> reference() const = 0;
};

class World {
 public:
  virtual ~World() = default;
  /// The robot, or nullptr in a scenario without one.
  virtual Robot* robot() = 0;
  virtual double time() const = 0;
  virtual std::vector<ObjectInfo> objects() const = 0;
  virtual std::optional<ObjectInfo> object(const std::string& name) const = 0;
  virtual std::vector<ContactInfo> contacts() const = 0;
  /// The ground plane (z = 0) as a fixed object named "floor" (a box whose top face is the
  /// plane), or nothing when the scenario has `world.floor: false`. Not among objects().
  virtual std::optional<ObjectInfo> floor() const { return std::nullopt; }
};

}  // namespace relact
