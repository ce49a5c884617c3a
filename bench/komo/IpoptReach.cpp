#include "IpoptReach.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>

#include "komo/StepCollisions.h"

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
        collisions_(p),
        q_(p.n) {
    none_.mu = 1.0;
    data_.floatingBase = p.floatingBase;
    perStep_ = static_cast<int>(p.pairs.size());
  }
  IpoptOutcome outcome;

  bool get_nlp_info(Index& n, Index& m, Index& nnzJac, Index& nnzH,
                    IndexStyleEnum& style) override {
    n = p_.variables();
    m = p_.T * perStep_;
    // Step 1's constraints depend on q_1 (q_0 is fixed), later ones on q_{t-1} and q_t.
    nnzJac = perStep_ * p_.n + (p_.T - 1) * perStep_ * 2 * p_.n;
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
        const int t = c / perStep_;  // 0-based: variables of q_{t+1} start at t n
        for (int j = t == 0 ? 0 : -p_.n; j < p_.n; ++j, ++k) {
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
  /// Distances (into g) or their gradients (into jac), the same sampled constraint as KOMO's
  /// (StepCollisions): the smallest distance over the samples of the move into each step.
  void distances(const Number* x, Number* g, Number* jac) {
    const int n = p_.n;
    Number* out = jac;
    for (int t = 0, c = 0; t < p_.T; ++t) {
      q_ = Eigen::Map<const Eigen::VectorXd>(x + t * n, n);
      from_ =
          t == 0 ? p_.q0 : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x + (t - 1) * n, n));
      p_.model.forwardKinematics(q_, data_);
      collisions_.evaluate(from_, q_, data_);
      for (int i = 0; i < perStep_; ++i, ++c) {
        const StepCollisions::PairDistance& r = collisions_.result(i);
        if (g) g[c] = r.distance;
        if (!jac) continue;
        if (t > 0) {
          Eigen::Map<Eigen::VectorXd>(out, n) = (1 - r.s) * r.gradient;
          out += n;
        }
        Eigen::Map<Eigen::VectorXd>(out, n) = r.s * r.gradient;
        out += n;
      }
    }
  }

  const Problem& p_;
  Problem objective_;
  Evaluator eval_;
  Evaluation e_;
  Multipliers none_;
  KinematicData data_;
  StepCollisions collisions_;
  Eigen::VectorXd q_, from_;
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
