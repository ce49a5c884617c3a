#pragma once
// A KOMO problem bound to a robot, its current configuration and the world's objects, and the
// evaluation of its Gauss-Newton model.
//
// Variables x = (q_1, ..., q_T), each of size n; q_0 (and q_{-1} = q_0 for k = 2) are the fixed
// start. Objective f(x) = sum of squared features:
//   smoothness  w * (Delta^k q_t) / tau^k * sqrt(tau)   (so f approximates w^2 * int |q^(k)|^2 dt)
//   velocity    w * (Delta q_t) / tau * sqrt(tau)        (optional, k = 2)
//   rest        w * (Delta q_t) / tau                     over its window
//   reach       w * (p_frame(q_t) - target)               over its window
// Inequalities g(x) <= 0 per step: joint limits, margin - distance(body, object).
#include <relact/KinematicModel.h>
#include <relact/Shapes.h>

#include <memory>
#include <string>
#include <vector>

#include "komo/BandedCholesky.h"
#include "komo/CollisionPairs.h"
#include "komo/Specs.h"

namespace relact::komo {

struct ReachTask {
  int frame = -1;
  Eigen::Vector3d target;
  int tBegin = 1, tEnd = 1;  ///< steps, inclusive, 1..T
  double weight = 1.0;
  double tolerance = 0.01;
  std::string description;  ///< "endeff -> objA", for messages
};

/// A linear feature scale * sum_s coefficient(order, s) * q_{t-s}: a finite difference.
struct DifferenceTerm {
  int t = 1;
  int order = 2;
  double scale = 1.0;
};

class Problem {
 public:
  /// Throws SpecsError when the specs name an unknown frame or object. `floatingBase`: where a
  /// floating-base robot's base stands (RobotState::basePose); ignored for a fixed base.
  Problem(const Specs& specs, const KinematicModel& model, const Eigen::VectorXd& q0,
          const std::vector<ObjectInfo>& objects,
          const Eigen::Isometry3d& floatingBase = Eigen::Isometry3d::Identity());

  const KinematicModel& model;
  int T, n, k;
  double tau;  ///< seconds per step
  Eigen::VectorXd q0;
  std::vector<ReachTask> reach;
  std::vector<DifferenceTerm> differences;
  std::vector<int> limitedJoints;  ///< joints with finite limits, when joint limits are on
  Eigen::VectorXd lower, upper;    ///< limits shrunk by the margin
  double margin = 0.0;
  std::vector<ObjectInfo> obstacles;  ///< objects of the collision constraint
  /// (body, obstacle) pairs that keep the margin at every step. Bodies on links rigidly on the
  /// base (which no motion separates from what they stand on) are in no pair.
  std::vector<CollisionPair> pairs;
  /// Pairs left out because no motion can give them the margin (reported as warnings).
  std::vector<UnmovablePair> unmovable;
  /// Column b: motionRates of collision body b (how fast joint motions move it at most).
  Eigen::MatrixXd bodyRates;
  /// Largest motion of a body between two collision samples of a step (StepCollisions): the
  /// smallest radius of a constrained body, so that none passes through a thin wall unseen.
  double sampleSpacing = 1.0;
  /// Where a floating-base robot's base stands (RobotState::basePose) while the plan runs.
  Eigen::Isometry3d floatingBase = Eigen::Isometry3d::Identity();

  int variables() const { return T * n; }
  int constraintsPerStep() const {
    return 2 * static_cast<int>(limitedJoints.size()) + static_cast<int>(pairs.size());
  }
  /// Configuration at step t (0..T) of a variable vector.
  Eigen::VectorXd configuration(const Eigen::VectorXd& x, int t) const {
    return t <= 0 ? q0 : Eigen::VectorXd(x.segment((t - 1) * n, n));
  }
  /// x with every step at q0: KOMO's usual initialisation.
  Eigen::VectorXd stationary() const { return q0.replicate(T, 1); }
};

/// Augmented Lagrangian multipliers and penalty of the inequalities.
struct Multipliers {
  Eigen::VectorXd lambda;  ///< one per constraint, >= 0
  double mu = 1.0;
};

/// The result of one evaluation, with preallocated storage for the Gauss-Newton model.
struct Evaluation {
  double cost = 0;           ///< f(x)
  double merit = 0;          ///< f(x) + (mu/2) sum max(0, g + lambda/mu)^2
  double maxViolation = 0;   ///< max(0, max g)
  Eigen::VectorXd g;         ///< constraint values, T x constraintsPerStep
  BandedMatrix hessian;      ///< J^T J of the merit's squared features (half the GN Hessian)
  Eigen::VectorXd gradient;  ///< J^T phi (half the gradient)
};

class StepCollisions;

/// Evaluates features and their Jacobians; allocation-free after construction.
class Evaluator {
 public:
  explicit Evaluator(const Problem& problem);
  ~Evaluator();
  Evaluation makeEvaluation() const;
  void evaluate(const Eigen::VectorXd& x, const Multipliers& m, bool derivatives, Evaluation& out);

 private:
  void addDifferences(const Eigen::VectorXd& x, bool derivatives, Evaluation& out);
  void addStep(int t, const Eigen::VectorXd& x, const Multipliers& m, bool derivatives,
               Evaluation& out);
  /// Marks in measure_ the pairs of step t that can be active; true when there is one.
  bool selectPairs(int t, const Eigen::VectorXd& x, const Multipliers& m);
  void addCollisions(int t, const Eigen::VectorXd& x, const Multipliers& m, bool derivatives,
                     Evaluation& out);
  void addInequality(double g, double lambda, double mu, bool derivatives, Evaluation& out);
  /// sign * q_joint - limit <= 0.
  void addJointLimit(int joint, double g, double sign, const Multipliers& m, bool derivatives,
                     Evaluation& out);
  /// A collision constraint whose worst sample lies between q_{t-1} and q_t: its gradient
  /// couples the two steps.
  void addCoupledInequality(int t, double g, double s, const Eigen::VectorXd& distanceGradient,
                            double lambda, double mu, bool derivatives, Evaluation& out);

  const Problem& p_;
  BandedMatrix constantHessian_;  ///< the difference terms are linear: their J^T J is fixed
  KinematicData data_;
  Eigen::VectorXd q_, distanceGradient_, inequalityGradient_, from_, step_;
  Eigen::MatrixXd jacobian_, blockHessian_;
  Eigen::VectorXd blockGradient_;
  bool blockTouched_ = false;  ///< whether the current step added to blockHessian_/Gradient_
  Eigen::VectorXd feature_;    ///< one difference term's value
  Eigen::VectorXd pairGradient_;  ///< 2n: with respect to q_{t-1}, then q_t
  Eigen::MatrixXd pairHessian_;
  int constraintIndex_ = 0;
  std::unique_ptr<StepCollisions> collisions_;
  /// Skipping pairs that cannot be active: per step a reference configuration (the q_t its
  /// pairs were last measured at) and per (step, pair) a lower bound on the pair's distance
  /// there (the measured one, or for a pair not measured then its bound moved along). Distances
  /// change by at most bodyRates . |dq|, so a pair whose bound stays beyond margin + lambda/mu
  /// adds nothing and needs no measurement. One reference per step, not per pair: |q_t -
  /// reference| is computed once for all pairs.
  Eigen::VectorXd lastDistance_;
  Eigen::MatrixXd reference_;    ///< n x T
  Eigen::VectorXd away_;         ///< |q_t - reference| of the current step
  std::vector<int> pairBodies_;  ///< the collision bodies in a pair, each once
  std::vector<int> pairBody_;    ///< per pair: its body's index in pairBodies_
  /// Per entry of pairBodies_, at the current step: bodyRates . away_ and bodyRates . |q_t -
  /// q_{t-1}| (how far the body may have moved from the reference and along the move).
  std::vector<double> bodyDrift_, bodyMove_;
  std::vector<char> measure_;     ///< per pair of the current step: 1 to measure
  Eigen::VectorXd lowerBound_;    ///< per pair of the current step, when not measured
  std::vector<char> reachSteps_;  ///< per step 0..T: 1 when a reach task needs kinematics
};

}  // namespace relact::komo
