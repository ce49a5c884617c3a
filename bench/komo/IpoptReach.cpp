#include "IpoptReach.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>

namespace relact::komo::bench {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// A copy of the problem without inequalities: its Evaluator gives f, grad f and J^T J.
Problem objectiveOnly(const Problem& p) {
  Problem o = p;
  o.limitedJoints.clear();
  o.pairs.clear();
  return o;
}

class ReachNlp : public Ipopt::TNLP {
 public:
  explicit ReachNlp(const Problem& p)
      : p_(p),
        objective_(objectiveOnly(p)),
        eval_(objective_),
        e_(eval_.makeEvaluation()),
        data_(p.model.createData()),
        q_(p.n),
        grad_(p.n) {
    none_.mu = 1.0;
    perStep_ = static_cast<int>(p.pairs.size());
  }
  IpoptOutcome outcome;

  bool get_nlp_info(Index& n, Index& m, Index& nnzJac, Index& nnzH,
                    IndexStyleEnum& style) override {
    n = p_.variables();
    m = p_.T * perStep_;
    nnzJac = m * p_.n;
    nnzH = 0;
    for (int i = 0; i < n; ++i) nnzH += i - std::max(0, i - e_.hessian.bandwidth()) + 1;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (int i = 0; i < n; ++i) {
      const int j = i % p_.n;
      const bool limited =
          std::find(p_.limitedJoints.begin(), p_.limitedJoints.end(), j) != p_.limitedJoints.end();
      xl[i] = limited ? p_.lower[j] : -2e19;
      xu[i] = limited ? p_.upper[j] : 2e19;
    }
    for (int i = 0; i < m; ++i) {
      gl[i] = p_.margin;
      gu[i] = 2e19;
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    Eigen::Map<Eigen::VectorXd>(x, n) = p_.stationary();
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    eval_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), none_, false, e_);
    f = e_.cost;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    eval_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), none_, true, e_);
    Eigen::Map<Eigen::VectorXd>(g, n) = 2.0 * e_.gradient;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    distances(x, g, nullptr);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (int c = 0, k = 0; c < m; ++c) {
        const int t = c / perStep_;
        for (int j = 0; j < p_.n; ++j, ++k) {
          iRow[k] = c;
          jCol[k] = t * p_.n + j;
        }
      }
      return true;
    }
    distances(x, nullptr, values);
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number objFactor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    const int bw = e_.hessian.bandwidth();
    if (!values) {
      for (int i = 0, k = 0; i < n; ++i)
        for (int j = std::max(0, i - bw); j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    // Gauss-Newton: the objective's 2 J^T J; the constraints' curvature is left out.
    eval_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), none_, true, e_);
    for (int i = 0, k = 0; i < n; ++i)
      for (int j = std::max(0, i - bw); j <= i; ++j, ++k)
        values[k] = 2.0 * objFactor * e_.hessian.at(i, j);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities*) override {
    outcome.solved = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    outcome.status = std::to_string(static_cast<int>(status));
    outcome.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    outcome.iterations = data ? data->iter_count() : 0;
  }

 private:
  /// Distances (into g) or their gradients (into jac, n values per constraint).
  void distances(const Number* x, Number* g, Number* jac) {
    for (int t = 0, c = 0; t < p_.T; ++t) {
      q_ = Eigen::Map<const Eigen::VectorXd>(x + t * p_.n, p_.n);
      p_.model.forwardKinematics(q_, data_);
      for (const CollisionPair& pair : p_.pairs) {
        const double d = p_.model.distance(data_, pair.body, p_.obstacles[pair.object], grad_);
        if (g) g[c] = d;
        if (jac) Eigen::Map<Eigen::VectorXd>(jac + c * p_.n, p_.n) = grad_;
        ++c;
      }
    }
  }

  const Problem& p_;
  Problem objective_;
  Evaluator eval_;
  Evaluation e_;
  Multipliers none_;
  KinematicData data_;
  Eigen::VectorXd q_, grad_;
  int perStep_ = 0;
};

}  // namespace

IpoptOutcome solveWithIpopt(const Problem& problem, double tolerance) {
  Ipopt::SmartPtr<ReachNlp> nlp = new ReachNlp(problem);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-6);
  app->Options()->SetNumericValue("constr_viol_tol", tolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetIntegerValue("max_iter", 1000);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return {};
  app->OptimizeTNLP(nlp);
  return nlp->outcome;
}

}  // namespace relact::komo::bench
