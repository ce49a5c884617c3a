// KOMO on the 7-DOF reach around the obstacle (configs/komo/reach_objA.yaml, the scene of
// SPEC §8) for T = 25, 50, 100, 200; IPOPT on the identical problem when built with it.
//   bench_komo [runs]     prints a Markdown table; medians over `runs` (default 7)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "TestArms.h"
#include "komo/Solver.h"
#ifdef KOMO_BENCH_IPOPT
#include "IpoptReach.h"
#endif

using namespace relact;
using namespace relact::komo;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Objective f(x) and the largest violation (limits, margin - distance), computed from x alone.
struct Quality {
  double cost, violation, reachExcess;
};
Quality assess(const Problem& p, const Eigen::VectorXd& x) {
  Problem objective = p;
  objective.limitedJoints.clear();
  objective.pairs.clear();
  Evaluator ev(objective);
  Evaluation e = ev.makeEvaluation();
  ev.evaluate(x, Multipliers{Eigen::VectorXd(), 1.0}, false, e);
  KinematicData d = p.model.createData();
  Eigen::VectorXd g(p.n);
  double violation = 0;
  for (int t = 1; t <= p.T; ++t) {
    const Eigen::VectorXd q = p.configuration(x, t);
    for (int j : p.limitedJoints)
      violation = std::max({violation, q[j] - p.upper[j], p.lower[j] - q[j]});
    p.model.forwardKinematics(q, d);
    for (const CollisionPair& pair : p.pairs)
      violation = std::max(violation,
                           p.margin - p.model.distance(d, pair.body, p.obstacles[pair.object], g));
  }
  Eigen::MatrixXd traj(p.n, p.T + 1);
  for (int t = 0; t <= p.T; ++t) traj.col(t) = p.configuration(x, t);
  return {e.cost, violation, reachExcess(p, traj)};
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const KinematicModel model = testarms::arm7();
  Eigen::VectorXd q0(7);
  q0 << 0, -0.4, 0, -2.0, 0, 1.6, 0.8;
  const std::vector<ObjectInfo> scene = testarms::referenceScene();
  std::printf("| T | KOMO ms | KOMO iters | KOMO cost | KOMO max viol | KOMO on target");
#ifdef KOMO_BENCH_IPOPT
  std::printf(" | IPOPT ms | IPOPT iters | IPOPT cost | IPOPT max viol | speed-up");
#endif
  std::printf(" |\n|---|---|---|---|---|---");
#ifdef KOMO_BENCH_IPOPT
  std::printf("|---|---|---|---|---");
#endif
  std::printf("|\n");
  for (int T : {25, 50, 100, 200}) {
    Specs specs = loadSpecs(std::string(KOMO_CONFIG_DIR) + "/reach_objA.yaml");
    specs.T = T;
    const Problem problem(specs, model, q0, scene);
    std::vector<double> times;
    Result r;
    for (int i = 0; i < runs; ++i) {
      r = solve(problem, specs.solver);
      times.push_back(1e3 * r.seconds);
    }
    const Quality k = assess(problem, r.x);
    const double komoMs = median(times);
    std::printf("| %d | %.2f | %d | %.4f | %.1e | %s", T, komoMs, r.iterations, k.cost, k.violation,
                k.reachExcess <= 0 ? "yes" : "no");
#ifdef KOMO_BENCH_IPOPT
    std::vector<double> ipoptTimes;
    bench::IpoptOutcome ip;
    for (int i = 0; i < std::max(1, runs / 2); ++i) {
      const auto start = std::chrono::steady_clock::now();
      ip = bench::solveWithIpopt(problem, specs.solver.constraintTolerance);
      ipoptTimes.push_back(
          1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    const double ipoptMs = median(ipoptTimes);
    if (ip.x.size() == problem.variables()) {
      const Quality q = assess(problem, ip.x);
      std::printf(" | %.2f | %d | %.4f | %.1e | %.1fx", ipoptMs, ip.iterations, q.cost, q.violation,
                  ipoptMs / komoMs);
    } else {
      std::printf(" | failed (%s) | | | |", ip.status.c_str());
    }
#endif
    std::printf(" |\n");
    std::fflush(stdout);
  }
}
