#include "komo/Solver.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "komo/ProblemChecks.h"

namespace relact::komo {

const char* statusName(Status s) {
  switch (s) {
    case Status::Converged:
      return "converged";
    case Status::Stopped:
      return "stopped";
    case Status::MaxIterations:
      return "iteration limit";
    case Status::NumericalFailure:
      return "numerical failure";
    case Status::InfeasibleStart:
      return "infeasible start";
  }
  return "?";
}

namespace {

/// Scales a step so that no joint moves more than maxStep: a simple trust region that keeps
/// Gauss-Newton from jumping through obstacles on its first steps.
void limitStep(Eigen::VectorXd& step, double maxStep) {
  const double largest = step.cwiseAbs().maxCoeff();
  if (largest > maxStep) step *= maxStep / largest;
}

double meanDiagonal(const BandedMatrix& H) {
  double sum = 0;
  for (int i = 0; i < H.size(); ++i) sum += H.at(i, i);
  return sum / std::max(1, H.size());
}

Eigen::MatrixXd toTrajectory(const Problem& p, const Eigen::VectorXd& x) {
  Eigen::MatrixXd traj(p.n, p.T + 1);
  traj.col(0) = p.q0;
  for (int t = 1; t <= p.T; ++t) traj.col(t) = x.segment((t - 1) * p.n, p.n);
  return traj;
}

class AugmentedLagrangian {
 public:
  AugmentedLagrangian(const Problem& p, const SolverOptions& o)
      : p_(p), o_(o), eval_(p), current_(eval_.makeEvaluation()), trial_(eval_.makeEvaluation()) {
    m_.lambda.setZero(current_.g.size());
    m_.mu = o.penalty;
    factor_.resize(p.variables(), (p.k + 1) * p.n - 1);
  }

  Result run(const Eigen::VectorXd& x0, const IterationCallback& log, const StopFlag& stop) {
    Result r;
    x_ = x0;
    eval_.evaluate(x_, m_, true, current_);
    double damping = 1e-6 * meanDiagonal(current_.hessian);
    double outerViolation = current_.maxViolation;
    int outer = 0, inner = 0;
    for (r.iterations = 0; r.iterations < o_.maxIterations;) {
      if (stop && stop()) return finish(r, Status::Stopped, "stop requested");
      const double used = damping;
      const double before = current_.merit;
      trials_ = 0;  // stays 0 when the factorisation fails
      const bool accepted = newtonStep(damping) && lineSearch(stop);
      if (stop && stop()) return finish(r, Status::Stopped, "stop requested");
      if (nan_ || !std::isfinite(current_.merit))
        return finish(r, Status::NumericalFailure, "NaN in the objective or the step");
      ++r.iterations;
      // Levenberg: trust the Gauss-Newton model more after a full step, less after a failure.
      damping =
          accepted ? std::max(damping * (alpha_ == 1.0 ? 0.2 : 1.0), minDamping()) : damping * 4;
      if (accepted) ++inner;
      if (log)
        log({r.iterations, outer, current_.cost, current_.maxViolation, used, accepted,
             accepted ? alpha_ : 0.0, trials_});
      const double decrease = before - current_.merit;
      // A merit falling by less than 3e-4 of itself: the multipliers, not more steps, are what
      // is missing (1e-4 spent 2-4 more steps per round on the iiwa for the same result).
      const bool small = (accepted && alpha_ * stepNorm_ < o_.stepTolerance) ||
                         (accepted && decrease < 3e-4 * std::abs(current_.merit));
      const bool stuck =
          !accepted && damping > 1e10 * std::max(1.0, meanDiagonal(current_.hessian));
      if (!small && !stuck && inner < o_.innerSteps) continue;
      if (current_.maxViolation <= o_.constraintTolerance && (small || stuck))
        return finish(r, Status::Converged, "");
      updateMultipliers(outerViolation);
      outerViolation = current_.maxViolation;
      eval_.evaluate(x_, m_, true, current_);
      ++outer;
      inner = 0;
      if (stuck) damping = minDamping();
    }
    return finish(
        r, Status::MaxIterations,
        "no feasible solution within " + std::to_string(o_.maxIterations) + " iterations");
  }

 private:
  /// Solves (H + damping I) step = -gradient with the banded Cholesky factorisation.
  bool newtonStep(double damping) {
    factor_.assign(current_.hessian);
    factor_.addToDiagonal(damping);
    if (!factor_.factorize()) {
      step_.setZero(x_.size());
      return false;
    }
    step_ = -current_.gradient;
    factor_.solveInPlace(step_);
    limitStep(step_, o_.maxStep);
    stepNorm_ = step_.cwiseAbs().maxCoeff();
    return true;
  }

  /// Backtracking (Armijo) along the step; on success the trial becomes the current iterate.
  /// A stop request ends it between trials: on a long trajectory one trial's evaluation takes
  /// long enough that waiting for the whole search would keep the activity's worker past its
  /// stop timeout.
  bool lineSearch(const StopFlag& stop) {
    const double slope = current_.gradient.dot(step_);  // half the directional derivative
    // Halving, not quartering: a rejected full step mostly overshot a constraint that became
    // active, and half of it keeps more of the progress (fewer iterations on both shipped scenes).
    for (alpha_ = 1.0; alpha_ >= 1.0 / 256; alpha_ *= 0.5) {
      if (stop && stop()) return false;
      ++trials_;
      trialX_ = x_ + alpha_ * step_;
      eval_.evaluate(trialX_, m_, true, trial_);
      if (!std::isfinite(trial_.merit) || !trialX_.allFinite()) {
        nan_ = true;
        return false;
      }
      if (trial_.merit <= current_.merit + 0.02 * alpha_ * slope) {
        x_.swap(trialX_);
        std::swap(current_, trial_);
        return true;
      }
    }
    return false;
  }

  double minDamping() const { return 1e-9 * meanDiagonal(current_.hessian); }

  /// lambda <- max(0, lambda + mu g); raise mu when the violation fell too slowly.
  void updateMultipliers(double previousViolation) {
    m_.lambda = (m_.lambda + m_.mu * current_.g).cwiseMax(0.0);
    if (current_.maxViolation > 0.25 * previousViolation && m_.mu < 1e2 * o_.penalty) m_.mu *= 4;
  }

  Result& finish(Result& r, Status status, const std::string& message) {
    r.status = status;
    r.message = message;
    r.x = x_;
    r.trajectory = toTrajectory(p_, x_);
    r.cost = current_.cost;
    r.maxViolation = current_.maxViolation;
    return r;
  }

  const Problem& p_;
  const SolverOptions& o_;
  Evaluator eval_;
  Evaluation current_, trial_;
  Multipliers m_;
  BandedMatrix factor_;
  Eigen::VectorXd x_, trialX_, step_;
  double alpha_ = 1.0, stepNorm_ = 0.0;
  int trials_ = 0;  ///< evaluations of the last line search
  bool nan_ = false;
};

}  // namespace

Result solve(const Problem& problem, const SolverOptions& options, const Eigen::VectorXd& x0,
             const IterationCallback& log, const StopFlag& stop) {
  const auto start = std::chrono::steady_clock::now();
  Result r;
  if (std::string collision = startCollision(problem, options.constraintTolerance);
      !collision.empty()) {
    r.status = Status::InfeasibleStart;
    r.message = collision;
    r.x = x0;
    r.trajectory = toTrajectory(problem, x0);
    r.iterations = 0;
  } else {
    AugmentedLagrangian al(problem, options);
    r = al.run(x0, log, stop);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Result solve(const Problem& problem, const SolverOptions& options, const IterationCallback& log,
             const StopFlag& stop) {
  return solve(problem, options, problem.stationary(), log, stop);
}

double reachExcess(const Problem& p, const Eigen::MatrixXd& trajectory, std::string* worst) {
  KinematicData data = p.model.createData();
  data.floatingBase = p.floatingBase;
  double excess = -1e300;
  for (const ReachTask& r : p.reach) {
    for (int t = r.tBegin; t <= r.tEnd; ++t) {
      p.model.forwardKinematics(trajectory.col(t), data);
      const double error = (p.model.framePose(data, r.frame).translation() - r.target).norm();
      if (error - r.tolerance > excess) {
        excess = error - r.tolerance;
        if (worst) {
          std::ostringstream s;
          s << r.description << " is " << error << " m off at t=" << t * p.tau << " s (tolerance "
            << r.tolerance << " m)";
          *worst = s.str();
        }
      }
    }
  }
  return excess;
}

std::string rejectionReason(const Problem& p, const SolverOptions& o, const Result& r) {
  if (r.status == Status::NumericalFailure || r.status == Status::InfeasibleStart) return r.message;
  if (!r.trajectory.allFinite()) return "the trajectory contains NaN";
  std::ostringstream s;
  if (r.maxViolation > o.constraintTolerance) {
    s << "no feasible solution: a constraint is violated by " << r.maxViolation << " (tolerance "
      << o.constraintTolerance << ") after " << r.iterations << " iterations";
    return s.str();
  }
  std::string worst;
  if (reachExcess(p, r.trajectory, &worst) > 0) return "target missed: " + worst;
  return "";  // feasible and on target, even when the iteration limit came first
}

}  // namespace relact::komo
