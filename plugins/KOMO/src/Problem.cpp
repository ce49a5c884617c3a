#include "komo/Problem.h"

#include <algorithm>
#include <cmath>

#include "komo/StepCollisions.h"

namespace relact::komo {

namespace {

/// A thin finger's radius: finer collision sampling than this would cost more than it saves.
constexpr double kSmallestSampleSpacing = 0.01;

/// Coefficients of the backward difference of `order`: q_t, q_{t-1}, q_{t-2}.
constexpr double kDifference[3][3] = {{1, 0, 0}, {1, -1, 0}, {1, -2, 1}};

std::pair<int, int> steps(const TimeWindow& w, int T) {
  const int begin = std::max(1, static_cast<int>(std::ceil(w.begin * T - 1e-9)));
  const int end = std::max(begin, std::min(T, static_cast<int>(std::floor(w.end * T + 1e-9))));
  return {begin, end};
}

}  // namespace

Problem::Problem(const Specs& specs, const KinematicModel& m, const Eigen::VectorXd& start,
                 const std::vector<ObjectInfo>& objects, const Eigen::Isometry3d& base)
    : model(m),
      T(specs.T),
      n(m.dof()),
      k(specs.k),
      tau(specs.duration / specs.T),
      q0(start),
      floatingBase(base) {
  if (q0.size() != n)
    throw SpecsError(specs.file, 0, "",
                     "the robot's configuration has size " + std::to_string(q0.size()) +
                         ", the model " + std::to_string(n) + " joints");
  for (int t = 1; t <= T; ++t) {
    differences.push_back({t, k, specs.smoothnessWeight * std::pow(tau, 0.5 - k)});
    if (specs.velocityWeight > 0 && k > 1)
      differences.push_back({t, 1, specs.velocityWeight * std::pow(tau, -0.5)});
  }
  for (const RestObjective& r : specs.rest) {
    auto [b, e] = steps(r.time, T);
    for (int t = b; t <= e; ++t) differences.push_back({t, 1, r.weight / tau});
  }
  for (std::size_t i = 0; i < specs.reach.size(); ++i) {
    const ReachObjective& r = specs.reach[i];
    const std::string key = "objectives[" + std::to_string(i) + "]";
    ReachTask task;
    task.frame = model.frameId(r.frame);
    if (task.frame < 0)
      throw SpecsError(specs.file, r.line, key + ".frame",
                       "unknown frame '" + r.frame + "' (not a link or frame of the robot)");
    if (r.targetObject.empty()) {
      task.target = r.targetPoint + r.offset;
      task.description = r.frame + " -> point";
    } else {
      const ObjectInfo* o = findObject(objects, r.targetObject);
      if (!o)
        throw SpecsError(
            specs.file, r.line, key + ".target",
            "no world object '" + r.targetObject + "' (objects: " + objectNames(objects) + ")");
      task.target = o->pose.translation() + r.offset;
      task.description = r.frame + " -> " + r.targetObject;
    }
    std::tie(task.tBegin, task.tEnd) = steps(r.time, T);
    task.weight = r.weight;
    task.tolerance = r.tolerance;
    reach.push_back(task);
  }
  if (specs.jointLimits) {
    lower = m.lowerLimits().array() + specs.jointLimitMargin;
    upper = m.upperLimits().array() - specs.jointLimitMargin;
    for (int j = 0; j < n; ++j)
      if (std::isfinite(lower[j]) && std::isfinite(upper[j])) limitedJoints.push_back(j);
  }
  if (specs.collision) {
    margin = specs.collision->margin;
    obstacles = collisionObjects(specs, objects);
    KinematicData start = m.createData();
    start.floatingBase = floatingBase;
    m.forwardKinematics(q0, start);
    CollisionPairs sorted = collisionPairs(m, start, obstacles, margin, specs.jointLimits);
    pairs = std::move(sorted.constrained);
    unmovable = std::move(sorted.unmovable);
    const auto& bodies = m.collisionBodies();
    bodyRates.setZero(n, static_cast<Eigen::Index>(bodies.size()));
    for (std::size_t b = 0; b < bodies.size(); ++b)
      bodyRates.col(static_cast<Eigen::Index>(b)) = motionRates(m, start, static_cast<int>(b));
    sampleSpacing = HUGE_VAL;
    for (const CollisionPair& pair : pairs)
      sampleSpacing =
          std::min(sampleSpacing, std::max(kSmallestSampleSpacing, bodies[pair.body].radius));
    if (pairs.empty()) sampleSpacing = 1.0;
  }
}

Evaluator::Evaluator(const Problem& problem)
    : p_(problem),
      data_(problem.model.createData()),
      q_(problem.n),
      distanceGradient_(problem.n),
      inequalityGradient_(problem.n),
      from_(problem.n),
      step_(problem.n),
      jacobian_(3, problem.n),
      blockHessian_(Eigen::MatrixXd::Zero(problem.n, problem.n)),
      blockGradient_(Eigen::VectorXd::Zero(problem.n)),
      feature_(problem.n),
      pairGradient_(2 * problem.n),
      pairHessian_(2 * problem.n, 2 * problem.n),
      collisions_(std::make_unique<StepCollisions>(problem)) {
  const int n = p_.n;
  const Eigen::Index slots = static_cast<Eigen::Index>(p_.T) * p_.pairs.size();
  lastDistance_.setConstant(slots, std::nan(""));
  reference_.setZero(n, p_.T);
  away_.setZero(n);
  for (const CollisionPair& pair : p_.pairs) {
    auto known = std::find(pairBodies_.begin(), pairBodies_.end(), pair.body);
    pairBody_.push_back(static_cast<int>(known - pairBodies_.begin()));
    if (known == pairBodies_.end()) pairBodies_.push_back(pair.body);
  }
  bodyDrift_.assign(pairBodies_.size(), 0.0);
  bodyMove_.assign(pairBodies_.size(), 0.0);
  measure_.assign(p_.pairs.size(), 1);
  reachSteps_.assign(static_cast<std::size_t>(p_.T) + 1, 0);
  for (const ReachTask& r : p_.reach)
    for (int t = r.tBegin; t <= r.tEnd; ++t) reachSteps_[static_cast<std::size_t>(t)] = 1;
  lowerBound_.setZero(static_cast<Eigen::Index>(p_.pairs.size()));
  constantHessian_.resize(p_.variables(), (p_.k + 1) * n - 1);
  for (const DifferenceTerm& d : p_.differences) {
    for (int s = 0; s <= d.order; ++s) {
      for (int r = s; r <= d.order; ++r) {  // step t-s is the later one: its row is the larger
        const int ts = d.t - s, tr = d.t - r;
        if (tr < 1) continue;
        const double v = d.scale * d.scale * kDifference[d.order][s] * kDifference[d.order][r];
        for (int a = 0; a < n; ++a) constantHessian_.at((ts - 1) * n + a, (tr - 1) * n + a) += v;
      }
    }
  }
}

Evaluator::~Evaluator() = default;

Evaluation Evaluator::makeEvaluation() const {
  Evaluation e;
  e.g.setZero(p_.T * p_.constraintsPerStep());
  e.hessian.resize(p_.variables(), (p_.k + 1) * p_.n - 1);
  e.gradient.setZero(p_.variables());
  return e;
}

void Evaluator::evaluate(const Eigen::VectorXd& x, const Multipliers& m, bool derivatives,
                         Evaluation& out) {
  out.cost = 0;
  out.merit = 0;
  out.maxViolation = 0;
  if (derivatives) {
    out.hessian.assign(constantHessian_);
    out.gradient.setZero();
  }
  addDifferences(x, derivatives, out);
  constraintIndex_ = 0;
  for (int t = 1; t <= p_.T; ++t) {
    q_ = x.segment((t - 1) * p_.n, p_.n);
    // Kinematics only where a reach task or a collision pair needs it.
    const bool measure = selectPairs(t, x, m);
    if (measure || reachSteps_[t]) {
      data_.floatingBase = p_.floatingBase;
      p_.model.forwardKinematics(q_, data_);
    }
    addStep(t, x, m, derivatives, out);
  }
  out.merit += out.cost;
}

void Evaluator::addDifferences(const Eigen::VectorXd& x, bool derivatives, Evaluation& out) {
  const int n = p_.n;
  for (const DifferenceTerm& d : p_.differences) {
    feature_.setZero();
    for (int s = 0; s <= d.order; ++s) {
      const int ts = d.t - s;
      const double c = d.scale * kDifference[d.order][s];
      if (ts >= 1)  // not a conditional expression: its two types would make a temporary
        feature_ += c * x.segment((ts - 1) * n, n);
      else
        feature_ += c * p_.q0;
    }
    out.cost += feature_.squaredNorm();
    if (!derivatives) continue;
    for (int s = 0; s <= d.order; ++s) {
      const int ts = d.t - s;
      if (ts >= 1)
        out.gradient.segment((ts - 1) * n, n) += d.scale * kDifference[d.order][s] * feature_;
    }
  }
}

void Evaluator::addStep(int t, const Eigen::VectorXd& x, const Multipliers& m, bool derivatives,
                        Evaluation& out) {
  const KinematicModel& model = p_.model;
  if (blockTouched_) {  // most steps add nothing to their block: it stays zero
    blockHessian_.setZero();
    blockGradient_.setZero();
    blockTouched_ = false;
  }
  for (const ReachTask& r : p_.reach) {
    if (t < r.tBegin || t > r.tEnd) continue;
    const Eigen::Vector3d e = r.weight * (model.framePose(data_, r.frame).translation() - r.target);
    out.cost += e.squaredNorm();
    if (!derivatives) continue;
    model.framePositionJacobian(data_, r.frame, jacobian_);
    jacobian_ *= r.weight;
    blockTouched_ = true;
    blockHessian_.noalias() += jacobian_.transpose() * jacobian_;
    blockGradient_.noalias() += jacobian_.transpose() * e;
  }
  for (int j : p_.limitedJoints) {
    addJointLimit(j, q_[j] - p_.upper[j], 1.0, m, derivatives, out);
    addJointLimit(j, p_.lower[j] - q_[j], -1.0, m, derivatives, out);
  }
  if (!p_.pairs.empty()) addCollisions(t, x, m, derivatives, out);
  if (derivatives && blockTouched_) {
    out.hessian.addDiagonalBlock((t - 1) * p_.n, blockHessian_);
    out.gradient.segment((t - 1) * p_.n, p_.n) += blockGradient_;
  }
}

bool Evaluator::selectPairs(int t, const Eigen::VectorXd& x, const Multipliers& m) {
  const int n = p_.n;
  const int pairs = static_cast<int>(p_.pairs.size());
  if (pairs == 0) return false;
  if (t >= 2)
    from_ = x.segment((t - 2) * n, n);
  else
    from_ = p_.q0;
  const double* reference = reference_.col(t - 1).data();
  for (int j = 0; j < n; ++j) {
    step_[j] = std::abs(q_[j] - from_[j]);
    away_[j] = std::abs(q_[j] - reference[j]);
  }
  const int first =
      (t - 1) * p_.constraintsPerStep() + 2 * static_cast<int>(p_.limitedJoints.size());
  // Per body, not per pair: each body is in a pair with every obstacle near it. A plain loop:
  // Eigen's reductions of dynamic size cost more than the arithmetic at n = 7.
  for (std::size_t b = 0; b < pairBodies_.size(); ++b) {
    const double* rates = p_.bodyRates.col(pairBodies_[b]).data();
    double drift = 0, move = 0;
    for (int j = 0; j < n; ++j) {
      drift += rates[j] * away_[j];
      move += rates[j] * step_[j];
    }
    bodyDrift_[b] = drift;
    bodyMove_[b] = move;
  }
  bool any = false;
  for (int i = 0; i < pairs; ++i) {
    const Eigen::Index slot = static_cast<Eigen::Index>(t - 1) * pairs + i;
    measure_[i] = 1;
    if (std::isnan(lastDistance_[slot])) {
      any = true;
      continue;
    }
    // Every sample of the move is within |q_t - reference| + |q_t - q_{t-1}| of the reference.
    const int b = pairBody_[i];
    lowerBound_[i] = lastDistance_[slot] - bodyDrift_[b] - bodyMove_[b];
    if (lowerBound_[i] > p_.margin + m.lambda[first + i] / m.mu) measure_[i] = 0;
    any = any || measure_[i];
  }
  return any;
}

void Evaluator::addCollisions(int t, const Eigen::VectorXd&, const Multipliers& m, bool derivatives,
                              Evaluation& out) {
  const int pairs = static_cast<int>(p_.pairs.size());
  const bool measured = std::find(measure_.begin(), measure_.end(), 1) != measure_.end();
  if (measured) collisions_->evaluate(from_, q_, data_, &measure_, false);
  for (int i = 0; i < pairs; ++i) {
    const double lambda = m.lambda[constraintIndex_];
    const Eigen::Index slot = static_cast<Eigen::Index>(t - 1) * pairs + i;
    if (!measure_[i]) {  // g <= margin - lowerBound < -lambda/mu: inactive, exactly as measured
      addInequality(p_.margin - lowerBound_[i], lambda, m.mu, false, out);
      // q_t becomes the step's reference below: the bound moves there with it.
      if (measured) lastDistance_[slot] -= bodyDrift_[pairBody_[i]];
      continue;
    }
    const StepCollisions::PairDistance& r = collisions_->result(i);
    lastDistance_[slot] = r.distance;
    const double g = p_.margin - r.distance;
    // Only an active constraint needs its gradient, and only then is it computed.
    const bool active = derivatives && g + lambda / m.mu > 0;
    if (r.s < 1.0 && t >= 2) {
      addCoupledInequality(t, g, r.s, active ? collisions_->gradient(i) : r.gradient, lambda, m.mu,
                           active, out);
    } else {
      if (active) inequalityGradient_ = -r.s * collisions_->gradient(i);  // q_0 is fixed
      addInequality(g, lambda, m.mu, active, out);
    }
  }
  if (measured) reference_.col(t - 1) = q_;
}

void Evaluator::addCoupledInequality(int t, double g, double s,
                                     const Eigen::VectorXd& distanceGradient, double lambda,
                                     double mu, bool derivatives, Evaluation& out) {
  out.g[constraintIndex_++] = g;
  out.maxViolation = std::max(out.maxViolation, g);
  const double a = g + lambda / mu;
  if (a <= 0) return;
  out.merit += 0.5 * mu * a * a;
  if (!derivatives) return;
  const int n = p_.n;
  pairGradient_.head(n) = -(1 - s) * distanceGradient;
  pairGradient_.tail(n) = -s * distanceGradient;
  pairHessian_.noalias() = 0.5 * mu * pairGradient_ * pairGradient_.transpose();
  out.hessian.addDiagonalBlock((t - 2) * n, pairHessian_);
  out.gradient.segment((t - 2) * n, 2 * n) += 0.5 * mu * a * pairGradient_;
}

void Evaluator::addJointLimit(int joint, double g, double sign, const Multipliers& m,
                              bool derivatives, Evaluation& out) {
  // Its gradient is sign at `joint`: a diagonal entry of the Hessian, no vector products.
  const double lambda = m.lambda[constraintIndex_];
  out.g[constraintIndex_++] = g;
  out.maxViolation = std::max(out.maxViolation, g);
  const double a = g + lambda / m.mu;
  if (a <= 0) return;
  out.merit += 0.5 * m.mu * a * a;
  if (!derivatives) return;
  blockTouched_ = true;
  blockHessian_(joint, joint) += 0.5 * m.mu;
  blockGradient_[joint] += 0.5 * m.mu * a * sign;
}

void Evaluator::addInequality(double g, double lambda, double mu, bool derivatives,
                              Evaluation& out) {
  out.g[constraintIndex_++] = g;
  out.maxViolation = std::max(out.maxViolation, g);
  // Powell-Hestenes-Rockafellar: (mu/2) max(0, g + lambda/mu)^2 as one squared feature.
  const double a = g + lambda / mu;
  if (a <= 0) return;
  out.merit += 0.5 * mu * a * a;
  if (!derivatives) return;
  blockTouched_ = true;
  blockHessian_.noalias() += 0.5 * mu * inequalityGradient_ * inequalityGradient_.transpose();
  blockGradient_ += 0.5 * mu * a * inequalityGradient_;
}

}  // namespace relact::komo
