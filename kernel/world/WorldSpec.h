#pragma once
// The `world:` section of a scenario (SPEC §8): the robot, the objects, the simulation settings.
// Parsing only; SimWorld::create builds the simulation from it.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "relact/ConfigNode.h"
#include "relact/Shapes.h"

namespace relact::internal {

/// Where a value came from, so that later checks (e.g. q0 against the URDF's dof) can name it.
struct SourceLocation {
  std::string file;
  int line = 0;    ///< 1-based, 0 = unknown
  int column = 0;  ///< 1-based, 0 = unknown
};

/// A named frame on a link, e.g. `endeff: { link: link7, pos: [0, 0, 0.1] }`.
struct FrameAlias {
  std::string name, link;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw (URDF convention)
  SourceLocation where;
};

/// The simulated joint controller: tau = clamp(M(q) (kp e + kd de) + g(q), +-effort), see
/// docs/world.md. kp, kd are in 1/s^2 and 1/s (inertia-scaled, so one pair fits every joint).
struct DriverSpec {
  bool enabled = true;
  double kp = 2500.0;  ///< (2 pi 8 Hz)^2: stiff tracking, still stable at a 1 ms step
  double kd = 100.0;   ///< critically damped for kp
  bool gravityCompensation = true;
};

struct RobotSpec {
  std::string urdfPath;  ///< absolute, or relative to the working directory
  Eigen::VectorXd q0;    ///< empty: zeros, clamped into the joint limits
  Eigen::Isometry3d basePose = Eigen::Isometry3d::Identity();
  std::vector<FrameAlias> frames;
  DriverSpec driver;
  bool repairInertia = true;  ///< `repair_inertia`: repair slightly unphysical URDF inertias
  bool floatingBase = false;  ///< `floating_base`: the URDF's root becomes a free base
  SourceLocation where;    ///< the `robot:` node
  SourceLocation q0Where;  ///< the `q0:` node (or `robot:` when absent)
};

struct ObjectSpec {
  relact::ObjectInfo info;
  double mass = 0.0;  ///< free objects; 0 in the YAML means "from a density of 1000 kg/m^3"
  SourceLocation where;
};

enum class IntegratorType { SemiExplicitEuler, RungeKuttaMerson };

/// How a free object is mobilized in Simbody (same motion, different cost; SimWorld.cpp says
/// why). Not a scenario key; the benchmark and tests force one or the other. Automatic: Free
/// when resting objects sleep (a locked Free is one cheap body), TranslationAndBall otherwise.
enum class FreeObjectMobilizer { Automatic, TranslationAndBall, Free };

struct SimulationSpec {
  IntegratorType integrator = IntegratorType::SemiExplicitEuler;
  FreeObjectMobilizer freeObjectMobilizer = FreeObjectMobilizer::Automatic;
  double step = 1e-3;      ///< fixed step (semi-explicit Euler) or maximum step (RK-Merson), s
  double accuracy = 1e-4;  ///< RK-Merson only
  /// Resting free objects sleep until touched (FreeObjectSleep); semi-explicit Euler only.
  bool sleep = true;
};

struct ContactSpec {
  double friction = 0.5;        ///< Coulomb coefficient, robot-object and object-object
  double stiffnessScale = 1.0;  ///< multiplies the step-derived penalty stiffness
};

struct WorldSpec {
  std::optional<RobotSpec> robot;
  std::vector<ObjectSpec> objects;
  double gravity = -9.81;  ///< along world z, m/s^2
  bool floor = true;       ///< `floor`: a ground plane at z = 0 that robot and objects rest on
  SimulationSpec simulation;
  ContactSpec contact;
  std::string scenarioFile;
};

/// Parses the `world:` node of a scenario (docs/world.md). Paths are relative to its file.
/// Unknown keys, wrong types, bad shapes or sizes: InputError with the file, line and column,
/// worded as every configuration file's (relact/ConfigNode.h).
WorldSpec parseWorldSpec(const relact::ConfigNode& world);
/// The same for a node read with yaml-cpp (messages name it `world`).
WorldSpec parseWorldSpec(const YAML::Node& world, const std::string& scenarioFile);

/// Volume of a primitive shape, m^3.
double shapeVolume(const relact::Shape& shape);

}  // namespace relact::internal
