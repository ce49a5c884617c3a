#pragma once
// The KOMO problem handed to IPOPT: the same objective (sum of squares), the same analytic
// Jacobians and the Gauss-Newton Hessian 2 J^T J from komo_core's Evaluator; joint limits as
// variable bounds, collision distances >= margin as nonlinear constraints.
#include "komo/Problem.h"

namespace relact::komo::bench {

struct IpoptOutcome {
  bool solved = false;
  int iterations = 0;
  Eigen::VectorXd x;
  std::string status;
};

IpoptOutcome solveWithIpopt(const Problem& problem, double tolerance);

}  // namespace relact::komo::bench
