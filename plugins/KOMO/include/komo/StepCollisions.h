#pragma once
// The collision constraint of one time step, checked along the move into it and not only at the
// waypoint: the executor interpolates joints linearly between waypoints, so a body could pass
// through a thin wall between two of them. The move q(s) = from + s (to - from) is sampled at
// s = 1/S, 2/S, ..., 1, with S large enough that no body moves more than
// Problem::sampleSpacing between two samples (by the bound of motionRates); a pair's constraint
// is its smallest distance over the samples.
#include <vector>

#include "komo/Problem.h"

namespace relact::komo {

class StepCollisions {
 public:
  struct PairDistance {
    double distance = 0;       ///< smallest signed distance over the samples
    double s = 1;              ///< the sample where it is, in (0, 1]
    Eigen::VectorXd gradient;  ///< of the distance with respect to q at that sample
    BodyDistance closest;      ///< where the body is closest, at that sample
  };

  explicit StepCollisions(const Problem& problem);

  /// How many samples the move needs, counting only the bodies of the pairs in `which` (all
  /// when null). At least 1 (the waypoint), at most kMaxSamples.
  int samples(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
              const std::vector<char>* which = nullptr) const;

  /// Evaluates the pairs in `which` (all when null); `atTo` holds forward kinematics at `to`
  /// (with the problem's floating base). Without `gradients` the results' gradients are left
  /// for gradient(), which then needs `atTo` unchanged: a planner asks only for the gradients
  /// of the constraints that are active.
  void evaluate(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const KinematicData& atTo,
                const std::vector<char>* which = nullptr, bool gradients = true);
  const PairDistance& result(int pair) const { return results_[pair]; }
  /// The gradient of a pair's smallest distance, after evaluate() of the same move.
  const Eigen::VectorXd& gradient(int pair);

  static constexpr int kMaxSamples = 64;

 private:
  void measure(const KinematicData& data, double s, const std::vector<char>* which);

  const Problem& p_;
  KinematicData data_;
  double dataSample_ = -1;  ///< the sample data_ holds kinematics of (-1: none)
  const KinematicData* atTo_ = nullptr;
  Eigen::VectorXd from_, to_, q_;
  mutable Eigen::VectorXd step_;  ///< |to - from|, workspace of samples()
  std::vector<PairDistance> results_;
  std::vector<char> hasGradient_;
};

}  // namespace relact::komo
