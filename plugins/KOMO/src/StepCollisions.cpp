#include "komo/StepCollisions.h"

#include <cmath>

namespace relact::komo {

StepCollisions::StepCollisions(const Problem& problem)
    : p_(problem),
      data_(problem.model.createData()),
      from_(problem.n),
      to_(problem.n),
      q_(problem.n),
      step_(problem.n),
      results_(problem.pairs.size()),
      hasGradient_(problem.pairs.size(), 0) {
  data_.floatingBase = problem.floatingBase;
  for (PairDistance& r : results_) r.gradient.setZero(problem.n);
}

int StepCollisions::samples(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                            const std::vector<char>* which) const {
  const int n = p_.n;
  for (int j = 0; j < n; ++j) step_[j] = std::abs(to[j] - from[j]);
  double largest = 0;  // bound on how far any body moves
  for (std::size_t i = 0; i < p_.pairs.size(); ++i) {
    if (which && !(*which)[i]) continue;
    const double* rates = p_.bodyRates.col(p_.pairs[i].body).data();
    double moved = 0;
    for (int j = 0; j < n; ++j) moved += rates[j] * step_[j];
    largest = std::max(largest, moved);
  }
  if (!(largest < kMaxSamples * p_.sampleSpacing)) return kMaxSamples;  // also NaN, inf
  return std::max(1, static_cast<int>(std::ceil(largest / p_.sampleSpacing)));
}

void StepCollisions::evaluate(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                              const KinematicData& atTo, const std::vector<char>* which,
                              bool gradients) {
  from_ = from;
  to_ = to;
  atTo_ = &atTo;
  dataSample_ = -1;
  for (std::size_t i = 0; i < results_.size(); ++i) {
    results_[i].distance = HUGE_VAL;
    hasGradient_[i] = 0;
  }
  const int count = samples(from, to, which);
  for (int k = 1; k < count; ++k) {
    const double s = static_cast<double>(k) / count;
    q_ = from + s * (to - from);
    p_.model.forwardKinematics(q_, data_);
    dataSample_ = s;
    measure(data_, s, which);
  }
  measure(atTo, 1.0, which);
  if (!gradients) return;
  for (std::size_t i = 0; i < results_.size(); ++i)
    if (!which || (*which)[i]) gradient(static_cast<int>(i));
}

const Eigen::VectorXd& StepCollisions::gradient(int pair) {
  PairDistance& r = results_[pair];
  if (hasGradient_[pair]) return r.gradient;
  hasGradient_[pair] = 1;
  const KinematicData* data = atTo_;
  if (r.s < 1.0) {  // the sample's kinematics again, unless data_ still holds them
    if (dataSample_ != r.s) {
      q_ = from_ + r.s * (to_ - from_);
      p_.model.forwardKinematics(q_, data_);
      dataSample_ = r.s;
    }
    data = &data_;
  }
  p_.model.distanceGradient(*data, p_.pairs[pair].body, r.closest, r.gradient);
  return r.gradient;
}

void StepCollisions::measure(const KinematicData& data, double s, const std::vector<char>* which) {
  for (std::size_t i = 0; i < p_.pairs.size(); ++i) {
    if (which && !(*which)[i]) continue;
    const CollisionPair& pair = p_.pairs[i];
    const BodyDistance d = p_.model.bodyDistance(data, pair.body, p_.obstacles[pair.object]);
    PairDistance& r = results_[i];
    if (d.distance < r.distance) {
      r.distance = d.distance;
      r.s = s;
      r.closest = d;
    }
  }
}

}  // namespace relact::komo
