#pragma once
// Augmented Lagrangian with Gauss-Newton steps on the banded Hessian (Toussaint 2014).
#include <functional>
#include <string>

#include "komo/Problem.h"

namespace relact::komo {

struct IterationLog {
  int iteration = 0;
  int outer = 0;            ///< augmented Lagrangian round
  double cost = 0;          ///< objective f of the current iterate
  double maxViolation = 0;  ///< largest constraint violation of the current iterate
  double damping = 0;       ///< Levenberg damping used for this step
  bool accepted = false;    ///< whether the step lowered the merit
  double stepLength = 0;    ///< the fraction of the Gauss-Newton step the line search took
  int evaluations = 0;      ///< evaluations of the objective this iteration took
};

/// InfeasibleStart: the start configuration is in collision; nothing was iterated.
enum class Status { Converged, Stopped, MaxIterations, NumericalFailure, InfeasibleStart };
const char* statusName(Status s);

struct Result {
  Status status = Status::MaxIterations;
  Eigen::MatrixXd trajectory;  ///< n x (T + 1); column 0 is q_0
  Eigen::VectorXd x;           ///< the variables q_1..q_T stacked
  int iterations = 0;
  double cost = 0;
  double maxViolation = 0;
  double seconds = 0;
  std::string message;  ///< why, when not converged
};

using IterationCallback = std::function<void(const IterationLog&)>;
using StopFlag = std::function<bool()>;

/// Solves from x0 (e.g. problem.stationary()). `stop` is polled before every iteration. A start
/// configuration in collision (startCollision) returns at once with InfeasibleStart.
Result solve(const Problem& problem, const SolverOptions& options, const Eigen::VectorXd& x0,
             const IterationCallback& log = {}, const StopFlag& stop = {});
Result solve(const Problem& problem, const SolverOptions& options,
             const IterationCallback& log = {}, const StopFlag& stop = {});

/// Largest distance of each reach task's frame to its target over its window, minus its
/// tolerance: positive means missed. Also says which task is worst in `worst`.
double reachExcess(const Problem& problem, const Eigen::MatrixXd& trajectory,
                   std::string* worst = nullptr);

/// Why a result is not acceptable (empty when it is): not converged, a constraint violated
/// beyond the tolerance, a target missed, NaN.
std::string rejectionReason(const Problem& problem, const SolverOptions& options,
                            const Result& result);

}  // namespace relact::komo
