#include "komo/StepCollisions.h"

#include <cmath>

namespace relact::komo {

StepCollisions::StepCollisions(const Problem& problem)
    : p_(problem),
      data_(problem.model.createData()),
      q_(problem.n),
      gradient_(problem.n),
      step_(problem.n),
      results_(problem.pairs.size()) {
  data_.floatingBase = problem.floatingBase;
  for (PairDistance& r : results_) r.gradient.setZero(problem.n);
}

int StepCollisions::samples(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                            const std::vector<char>* which) const {
  step_ = (to - from).cwiseAbs();
  double largest = 0;  // bound on how far any body moves
  for (std::size_t i = 0; i < p_.pairs.size(); ++i) {
    if (which && !(*which)[i]) continue;
    largest = std::max(largest, p_.bodyRates.col(p_.pairs[i].body).dot(step_));
  }
  if (!(largest < kMaxSamples * p_.sampleSpacing)) return kMaxSamples;  // also NaN, inf
  return std::max(1, static_cast<int>(std::ceil(largest / p_.sampleSpacing)));
}

void StepCollisions::evaluate(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                              const KinematicData& atTo, const std::vector<char>* which) {
  for (std::size_t i = 0; i < results_.size(); ++i) results_[i].distance = HUGE_VAL;
  const int count = samples(from, to, which);
  for (int k = 1; k < count; ++k) {
    const double s = static_cast<double>(k) / count;
    q_ = from + s * (to - from);
    p_.model.forwardKinematics(q_, data_);
    measure(data_, s, which);
  }
  measure(atTo, 1.0, which);
}

void StepCollisions::measure(const KinematicData& data, double s, const std::vector<char>* which) {
  for (std::size_t i = 0; i < p_.pairs.size(); ++i) {
    if (which && !(*which)[i]) continue;
    const CollisionPair& pair = p_.pairs[i];
    const double d = p_.model.distance(data, pair.body, p_.obstacles[pair.object], gradient_);
    PairDistance& r = results_[i];
    if (d < r.distance) {
      r.distance = d;
      r.s = s;
      r.gradient = gradient_;
    }
  }
}

}  // namespace relact::komo
