// KOMO on the scenes the project ships, built by the kernel from their YAML as a run builds them:
// the reference experiment (configs/experiment/normal.yaml: the URDF arm with its base, table,
// objA, obstacle) and, when the third-party robots folder is there, the meshed KUKA iiwa in the
// same scene; the specs are configs/komo/reach_objA.yaml with T = 25, 50, 100, 200. IPOPT solves
// the identical problem when built with it; KOMO and IPOPT runs alternate, the same number of
// each, and every figure is a true median.
//   bench_komo [runs] [reference] [komo] [T=N] [log]   prints Markdown tables; `runs` of each
//                                   solver (default 7); `reference`: the reference scene only;
//                                   `komo`: KOMO alone (no IPOPT column), for profiling the solver;
//                                   `T=N`: that T only; `log`: KOMO's iterations of the last run;
//                                   `max_step=X`: solver.max_step X (rad) instead of the specs';
//                                   `perturb=SEED`: start and target moved randomly (perturb())
#include <relact/testing/Harness.h>
#include <time.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "komo/Solver.h"
#include "komo/StepCollisions.h"
#ifdef KOMO_BENCH_IPOPT
#include "IpoptReach.h"
#endif

using namespace relact;
using namespace relact::komo;
namespace fs = std::filesystem;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

/// This thread's CPU time: what the solver costs, apart from the time other processes on the
/// shared core take from it.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

struct Scene {
  std::string name;
  std::string yaml;     ///< a scenario with only the world (and kernel settings)
  std::string baseDir;  ///< where its relative paths start
};

/// The world of a scenario file, as a scenario of its own.
Scene sceneOf(const std::string& name, const std::string& file) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "world" << YAML::Value << YAML::LoadFile(file)["world"]
      << YAML::EndMap;
  return {name, out.c_str(), fs::path(file).parent_path().string()};
}

Scene meshedIiwa(const std::string& urdf) {
  return {"meshed iiwa (third-party, STL meshes)",
          "world:\n"
          "  robot:\n"
          "    urdf: " +
              urdf +
              "\n"
              "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
              "    frames: { endeff: { link: lbr_iiwa_link_7, pos: [0, 0, 0.1] } }\n"
              "  objects:\n"
              "    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0], "
              "fixed: true }\n"
              "    - { name: objA, shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.055] }\n"
              "    - { name: obstacle, shape: box, size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175], "
              "fixed: true }\n",
          ""};
}

/// Objective f(x), the largest violation of the sampled constraints (StepCollisions, as both
/// solvers see them) and of the joint limits, and whether the targets are met: from x alone.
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
  d.floatingBase = p.floatingBase;
  StepCollisions collisions(p);
  double violation = 0;
  for (int t = 1; t <= p.T; ++t) {
    const Eigen::VectorXd q = p.configuration(x, t);
    for (int j : p.limitedJoints)
      violation = std::max({violation, q[j] - p.upper[j], p.lower[j] - q[j]});
    p.model.forwardKinematics(q, d);
    collisions.evaluate(p.configuration(x, t - 1), q, d);
    for (std::size_t i = 0; i < p.pairs.size(); ++i)
      violation = std::max(violation, p.margin - collisions.result(static_cast<int>(i)).distance);
  }
  Eigen::MatrixXd traj(p.n, p.T + 1);
  for (int t = 0; t <= p.T; ++t) traj.col(t) = p.configuration(x, t);
  return {e.cost, violation, reachExcess(p, traj)};
}

void printHeader(bool withIpopt) {
  std::printf("| T | KOMO ms (CPU) | KOMO ms (wall) | iters | cost | max viol | on target");
  if (withIpopt)
    std::printf(
        " | IPOPT ms (CPU) | IPOPT ms (wall) | iters | cost | max viol | IPOPT / KOMO (CPU)");
  std::printf(" |\n|---|---|---|---|---|---|---");
  if (withIpopt) std::printf("|---|---|---|---|---|---");
  std::printf("|\n");
}

struct BenchOptions {
  int runs = 7;
  bool withIpopt = false;
  std::vector<int> steps{25, 50, 100, 200};
  bool log = false;
  double maxStep = 0;    ///< solver.max_step instead of the specs' (when > 0)
  int perturbation = 0;  ///< seed of a variation of the problem (perturb), 0: none
};

/// A variation of the problem, the same for every build: the start moved by up to 0.3 rad per
/// joint, the target by up to 10 cm across the table, 15 cm along it and 5 cm up.
void perturb(int seed, Eigen::VectorXd& q0, Eigen::Vector3d& targetOffset) {
  std::mt19937 random(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  for (Eigen::Index j = 0; j < q0.size(); ++j) q0[j] += 0.6 * unit(random);
  targetOffset +=
      Eigen::Vector3d(0.2 * unit(random), 0.3 * unit(random), 0.05 * (unit(random) + 0.5));
}

void printIteration(const IterationLog& l) {
  std::printf(
      "  iteration %2d outer %d cost %.5f violation %.1e damping %.1e step %.4f (%d trials)\n",
      l.iteration, l.outer, l.cost, l.maxViolation, l.damping, l.stepLength, l.evaluations);
}

void benchmark(const Scene& scene, const BenchOptions& o) {
  const int runs = o.runs;
  const bool withIpopt = o.withIpopt;
  testing::HarnessOptions options;
  options.baseDir = scene.baseDir;
  testing::Harness h("kernel: { rate_hz: 100 }\n" + scene.yaml, {}, options);
  Robot& robot = *h.world()->robot();
  const KinematicModel& model = robot.model();
  const RobotState start = robot.state();
  std::vector<ObjectInfo> objects = h.world()->objects();
  if (const auto floor = h.world()->floor()) objects.push_back(*floor);  // as the activity does
  std::printf("\n### %s: %d joints, %zu collision bodies\n\n", scene.name.c_str(), model.dof(),
              model.collisionBodies().size());
  printHeader(withIpopt);
  for (int T : o.steps) {
    Specs specs = loadSpecs(std::string(RELACT_CONFIGS_DIR) + "/komo/reach_objA.yaml");
    specs.T = T;
    if (o.maxStep > 0) specs.solver.maxStep = o.maxStep;
    Eigen::VectorXd q0 = start.q;
    if (o.perturbation > 0) perturb(o.perturbation, q0, specs.reach.at(0).offset);
    const Problem problem(specs, model, q0, objects, start.basePose);
    std::vector<double> komoCpu, komoWall, ipoptCpu, ipoptWall;
    Result r;
#ifdef KOMO_BENCH_IPOPT
    bench::IpoptOutcome ip;
#endif
    for (int i = 0; i < runs; ++i) {  // alternating, so both see the same load
      double c = cpuSeconds(), w = wallSeconds();
      const bool last = o.log && i == runs - 1;
      if (last)
        std::printf("\nT = %d, %zu constrained pairs, the last run's iterations:\n", T,
                    problem.pairs.size());
      r = solve(problem, specs.solver,
                last ? IterationCallback(printIteration) : IterationCallback());
      komoCpu.push_back(1e3 * (cpuSeconds() - c));
      komoWall.push_back(1e3 * (wallSeconds() - w));
#ifdef KOMO_BENCH_IPOPT
      if (!withIpopt) continue;
      c = cpuSeconds();
      w = wallSeconds();
      ip = bench::solveWithIpopt(problem, specs.solver.constraintTolerance);
      ipoptCpu.push_back(1e3 * (cpuSeconds() - c));
      ipoptWall.push_back(1e3 * (wallSeconds() - w));
#endif
    }
    const Quality k = assess(problem, r.x);
    std::printf("| %d | %.2f | %.2f | %d | %.4f | %.1e | %s", T, median(komoCpu), median(komoWall),
                r.iterations, k.cost, k.violation, k.reachExcess <= 0 ? "yes" : "no");
#ifdef KOMO_BENCH_IPOPT
    if (!withIpopt) {
    } else if (ip.x.size() == problem.variables()) {
      const Quality q = assess(problem, ip.x);
      std::printf(" | %.2f | %.2f | %d | %.4f | %.1e | %.1fx", median(ipoptCpu), median(ipoptWall),
                  ip.iterations, q.cost, q.violation, median(ipoptCpu) / median(komoCpu));
    } else {
      std::printf(" | failed (%s) | | | | |", ip.status.c_str());
    }
#endif
    std::printf(" |\n");
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions o;
  o.runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  bool referenceOnly = false;
#ifdef KOMO_BENCH_IPOPT
  o.withIpopt = true;
#endif
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "reference") referenceOnly = true;
    if (a == "komo") o.withIpopt = false;
    if (a == "log") o.log = true;
    if (a.rfind("T=", 0) == 0) o.steps = {std::max(1, std::atoi(a.c_str() + 2))};
    if (a.rfind("max_step=", 0) == 0) o.maxStep = std::atof(a.c_str() + 9);
    if (a.rfind("perturb=", 0) == 0) o.perturbation = std::atoi(a.c_str() + 8);
  }
  std::printf("load average at the start: %s; %d runs of each solver, medians\n",
              loadAverage().c_str(), o.runs);
  benchmark(sceneOf("reference experiment (configs/experiment/normal.yaml, URDF arm7)",
                    std::string(RELACT_CONFIGS_DIR) + "/experiment/normal.yaml"),
            o);
  const std::string iiwa = std::string(RELACT_THIRD_PARTY_ROBOTS) + "/kuka_iiwa_meshes/model.urdf";
  if (referenceOnly)
    std::printf("\nmeshed iiwa not run (reference only)\n");
  else if (fs::exists(iiwa))
    benchmark(meshedIiwa(iiwa), o);
  else
    std::printf("\nmeshed iiwa skipped: %s is absent (set RELACT_THIRD_PARTY_ROBOTS)\n",
                iiwa.c_str());
  std::printf("\nload average at the end: %s\n", loadAverage().c_str());
}
