#pragma once
// A KOMO problem as the specs YAML file states it (SPEC §7), before it meets a robot and a world.
#include <relact/InputError.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace relact::komo {

/// An invalid specs file, or specs that do not fit the robot and the world: names the file, the
/// line and column, and the key (`objectives[0].frame`), worded as every configuration file's
/// mistakes (relact/ConfigNode.h). An InputError, so one catch serves every file kind.
class SpecsError : public relact::InputError {
 public:
  /// `what` follows the key in the message: "objectives[0].frame: unknown frame 'hand'".
  SpecsError(const std::string& file, int line, const std::string& key, const std::string& what,
             int column = 0);
  explicit SpecsError(const relact::InputError& error) : relact::InputError(error) {}
};

/// A time window as fractions of the duration, [0, 1].
struct TimeWindow {
  double begin = 1.0;
  double end = 1.0;
};

/// A frame's position reaches an object's position (or a fixed point) plus an offset.
struct ReachObjective {
  std::string frame;
  std::string targetObject;  ///< empty when targetPoint is used
  Eigen::Vector3d targetPoint = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  TimeWindow time;
  double weight = 100.0;    ///< scales the position error (m) in the sum of squares
  double tolerance = 0.01;  ///< largest acceptable error of the result (m)
  int line = 0;             ///< YAML line, for messages
};

/// Zero joint velocity over a window (usually the end).
struct RestObjective {
  TimeWindow time;
  double weight = 10.0;  ///< scales the velocity (rad/s)
};

struct CollisionConstraint {
  double margin = 0.02;              ///< distance every collision body keeps to the objects (m)
  std::vector<std::string> objects;  ///< empty: all world objects
  int line = 0;
};

struct SolverOptions {
  int maxIterations = 200;            ///< Gauss-Newton steps in total
  double constraintTolerance = 1e-3;  ///< largest acceptable violation (m or rad)
  double penalty = 1e2;               ///< initial augmented Lagrangian penalty mu
  /// Largest joint change per step (rad), a trust region. 0.25 rather than 0.5: the longer
  /// clipped steps of the first iterations overshoot into collisions the Gauss-Newton model
  /// does not yet see, and the line search then spends iterations on fractions of a step.
  double maxStep = 0.25;
  double stepTolerance = 1e-4;  ///< an inner loop ends when steps get this small (rad)
  int innerSteps = 30;          ///< Gauss-Newton steps per multiplier update, at most
};

struct Specs {
  std::string file;  ///< where it was read from (for messages)
  int T = 100;
  double duration = 4.0;
  int k = 2;
  std::string output = "trajectory.dat";
  double smoothnessWeight = 1.0;  ///< scales the k-th order differences (integrated over time)
  double velocityWeight = 0.0;    ///< optional velocity term for k = 2
  std::vector<ReachObjective> reach;
  std::vector<RestObjective> rest;
  std::optional<CollisionConstraint> collision;
  bool jointLimits = false;
  double jointLimitMargin = 0.0;  ///< rad kept inside the limits
  SolverOptions solver;
};

/// Reads and validates a specs file; throws SpecsError (also for a missing file).
Specs loadSpecs(const std::string& path);
/// The same for YAML text; `file` names it in messages.
Specs parseSpecs(const std::string& yaml, const std::string& file);

}  // namespace relact::komo
