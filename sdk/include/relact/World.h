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

/// A contact between a robot link and a world object (or two objects).
struct ContactInfo {
  std::string bodyA;
  std::string bodyB;
  double depth = 0.0;
};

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
