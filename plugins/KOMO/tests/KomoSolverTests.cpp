// KOMO through komo_core, on a hand-built copy of configs/robots/arm7.urdf (iiwa-like 7-DOF) in the
// reference scene (SPEC §8: table, objA, obstacle). Results are checked independently with the
// kinematics.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "TestArms.h"
#include "komo/BandedCholesky.h"
#include "komo/Solver.h"
#include "komo/Specs.h"
#include "komo/TrajectoryFile.h"

using namespace relact;
using namespace relact::komo;

namespace {

const std::string kConfigs = KOMO_CONFIG_DIR;

Eigen::VectorXd startConfiguration() {
  Eigen::VectorXd q0(7);
  q0 << 0, -0.4, 0, -2.0, 0, 1.6, 0.8;
  return q0;
}

/// Smallest distance of any collision body to `object` over the trajectory.
double smallestDistance(const KinematicModel& m, const Eigen::MatrixXd& traj,
                        const ObjectInfo& object) {
  KinematicData d = m.createData();
  Eigen::VectorXd g(m.dof());
  double smallest = 1e9;
  for (int t = 0; t < traj.cols(); ++t) {
    m.forwardKinematics(traj.col(t), d);
    for (int b = 0; b < static_cast<int>(m.collisionBodies().size()); ++b)
      smallest = std::min(smallest, m.distance(d, b, object, g));
  }
  return smallest;
}

Eigen::Vector3d framePosition(const KinematicModel& m, const Eigen::VectorXd& q,
                              const std::string& frame) {
  KinematicData d = m.createData();
  m.forwardKinematics(q, d);
  return m.framePose(d, m.frameId(frame)).translation();
}

/// The objective written out from its definition: integrated squared accelerations plus the
/// reach and rest terms of reach_objA.yaml, all at the final step.
double referenceCost(const KinematicModel& m, const Eigen::MatrixXd& traj, double tau,
                     const Eigen::Vector3d& target) {
  const int T = static_cast<int>(traj.cols()) - 1;
  double cost = 0;
  for (int t = 1; t <= T; ++t) {
    const Eigen::VectorXd before = t >= 2 ? traj.col(t - 2) : traj.col(0);
    const Eigen::VectorXd acc = (traj.col(t) - 2 * traj.col(t - 1) + before) / (tau * tau);
    cost += tau * acc.squaredNorm();
  }
  cost += std::pow(100.0, 2) * (framePosition(m, traj.col(T), "endeff") - target).squaredNorm();
  cost += std::pow(10.0, 2) * ((traj.col(T) - traj.col(T - 1)) / tau).squaredNorm();
  return cost;
}

struct Solved {
  KinematicModel model = testarms::arm7();
  Specs specs = loadSpecs(kConfigs + "/reach_objA.yaml");
  std::vector<ObjectInfo> scene = testarms::referenceScene();
  Problem problem{specs, model, startConfiguration(), scene};
  Result result = solve(problem, specs.solver);
};

const Solved& reachObjA() {
  static const Solved solved;
  return solved;
}

}  // namespace

TEST_CASE("banded Cholesky solves like a dense factorisation") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int p : {0, 1, 6, 20}) {
    const int N = 60;
    BandedMatrix A(N, p);
    for (int i = 0; i < N; ++i)
      for (int j = std::max(0, i - p); j <= i; ++j) A.at(i, j) = u(rng);
    Eigen::MatrixXd dense = A.toDense();
    // Make it positive definite while keeping the band: add a dominant diagonal.
    A.addToDiagonal(2.0 * (p + 1));
    dense += 2.0 * (p + 1) * Eigen::MatrixXd::Identity(N, N);
    CHECK((A.toDense() - dense).norm() < 1e-14);
    Eigen::VectorXd b = Eigen::VectorXd::Random(N), x = b, y;
    A.multiply(b, y);
    CHECK((y - dense * b).norm() < 1e-12);
    REQUIRE(A.factorize());
    A.solveInPlace(x);
    CHECK((x - dense.llt().solve(b)).norm() < 1e-10);
  }
  // KOMO factorises one matrix again and again, assigned from Hessians whose rows start at
  // different columns: nothing of an earlier factor may leak into a later one.
  BandedMatrix factor(40, 8);
  for (int round = 0; round < 3; ++round) {
    BandedMatrix M(40, 8);
    for (int i = 0; i < 40; ++i)
      for (int j = std::max(0, i - 8); j <= i; ++j)
        if (round == 1 || (round == 2 && (i + j) % 3 == 0) || i == j) M.at(i, j) = u(rng);
    M.addToDiagonal(20.0);
    const Eigen::MatrixXd dense = M.toDense();
    factor.assign(M);
    REQUIRE(factor.factorize());
    Eigen::VectorXd b = Eigen::VectorXd::Random(40), x = b;
    factor.solveInPlace(x);
    CHECK((x - dense.llt().solve(b)).norm() < 1e-10);
  }
  BandedMatrix indefinite(3, 1);
  indefinite.at(0, 0) = 1;
  indefinite.at(1, 0) = 2;
  indefinite.at(1, 1) = 1;
  indefinite.at(2, 2) = 1;
  CHECK_FALSE(indefinite.factorize());
}

TEST_CASE("the reach around the obstacle satisfies its constraints, checked independently") {
  const Solved& s = reachObjA();
  const KinematicModel& m = s.model;
  const Result& r = s.result;
  INFO("status " << statusName(r.status) << ", " << r.iterations << " iterations, violation "
                 << r.maxViolation);
  REQUIRE(r.status == Status::Converged);
  CHECK(rejectionReason(s.problem, s.specs.solver, r).empty());
  REQUIRE(r.trajectory.cols() == s.specs.T + 1);
  CHECK(r.trajectory.col(0) == startConfiguration());
  const double tol = 1e-3;
  for (int t = 0; t <= s.specs.T; ++t) {
    CHECK((r.trajectory.col(t).array() >= m.lowerLimits().array() - tol).all());
    CHECK((r.trajectory.col(t).array() <= m.upperLimits().array() + tol).all());
  }
  CHECK(smallestDistance(m, r.trajectory, s.scene[0]) >= 0.03 - tol);  // table
  CHECK(smallestDistance(m, r.trajectory, s.scene[2]) >= 0.03 - tol);  // obstacle
  const Eigen::Vector3d target(0.55, 0.25, 0.105);
  CHECK((framePosition(m, r.trajectory.col(s.specs.T), "endeff") - target).norm() < 0.01);
  // At rest at the end.
  const double tau = s.specs.duration / s.specs.T;
  CHECK((r.trajectory.col(s.specs.T) - r.trajectory.col(s.specs.T - 1)).norm() / tau < 0.05);
}

TEST_CASE("straight joint-space interpolation hits the obstacle; KOMO avoids it, costs less") {
  const Solved& s = reachObjA();
  const Eigen::MatrixXd& komo = s.result.trajectory;
  const int T = s.specs.T;
  Eigen::MatrixXd straight(7, T + 1);
  for (int t = 0; t <= T; ++t)
    straight.col(t) = komo.col(0) + (double(t) / T) * (komo.col(T) - komo.col(0));
  CHECK(smallestDistance(s.model, straight, s.scene[2]) < 0.0);  // penetrates the obstacle
  CHECK(smallestDistance(s.model, komo, s.scene[2]) > 0.0);
  const double tau = s.specs.duration / T;
  const Eigen::Vector3d target(0.55, 0.25, 0.105);
  const double komoCost = referenceCost(s.model, komo, tau, target);
  const double straightCost = referenceCost(s.model, straight, tau, target);
  CHECK(komoCost == doctest::Approx(s.result.cost).epsilon(1e-9));
  CHECK(komoCost < straightCost);
}

TEST_CASE("an unreachable target is rejected") {
  KinematicModel m = testarms::arm7();
  Specs specs = loadSpecs(kConfigs + "/unreachable.yaml");
  Problem p(specs, m, startConfiguration(), testarms::referenceScene());
  Result r = solve(p, specs.solver);
  const std::string reason = rejectionReason(p, specs.solver, r);
  CHECK(reason.find("target missed") != std::string::npos);
}

TEST_CASE("a stop request ends the solve within one iteration") {
  const Solved& s = reachObjA();
  bool stopNow = false;  // asked for once the third iteration is logged
  Result r = solve(
      s.problem, s.specs.solver, [&](const IterationLog& it) { stopNow = it.iteration == 3; },
      [&] { return stopNow; });
  CHECK(r.status == Status::Stopped);
  CHECK(r.iterations == 3);
}

TEST_CASE("a stop request during a line search ends it before the next trial") {
  const Solved& s = reachObjA();
  int calls = 0, iterations = 0;
  Result r = solve(
      s.problem, s.specs.solver, [&](const IterationLog&) { ++iterations; },
      [&] { return ++calls > 2; });  // the first check in the first iteration's line search
  CHECK(r.status == Status::Stopped);
  CHECK(r.iterations <= 1);
  CHECK(iterations == r.iterations);
}

TEST_CASE("every iteration is logged with its cost and violation") {
  const Solved& s = reachObjA();
  std::vector<IterationLog> logs;
  Result r = solve(s.problem, s.specs.solver, [&](const IterationLog& it) { logs.push_back(it); });
  REQUIRE(logs.size() == static_cast<std::size_t>(r.iterations));
  CHECK(logs.back().cost == doctest::Approx(r.cost));
  CHECK(logs.front().cost > logs.back().cost);
}

TEST_CASE("the log says how much of each step the line search took") {
  const Solved& s = reachObjA();
  int evaluations = 0;
  Result r = solve(s.problem, s.specs.solver, [&](const IterationLog& it) {
    if (it.accepted) CHECK((it.evaluations >= 1 && it.stepLength > 0 && it.stepLength <= 1));
    evaluations += it.evaluations;
  });
  CHECK(evaluations >= r.iterations);
}

TEST_CASE("pairs skipped as too far away change nothing: the same merit as measuring all") {
  // An evaluator keeps bounds from earlier evaluations and skips the pairs they prove inactive;
  // a fresh one measures every pair. Along the way from the start to the solution they agree.
  const Solved& s = reachObjA();
  const Problem& p = s.problem;
  Multipliers m;
  m.lambda.setZero(p.T * p.constraintsPerStep());
  m.mu = 100;
  Evaluator remembering(p);
  Evaluation kept = remembering.makeEvaluation();
  const Eigen::VectorXd from = p.stationary();
  for (int i = 0; i <= 10; ++i) {
    const Eigen::VectorXd x = from + (i / 10.0) * (s.result.x - from);
    remembering.evaluate(x, m, true, kept);
    Evaluator fresh(p);
    Evaluation all = fresh.makeEvaluation();
    fresh.evaluate(x, m, true, all);
    INFO("at " << i << "/10 of the way");
    CHECK(kept.merit == doctest::Approx(all.merit).epsilon(1e-12));
    CHECK(kept.maxViolation == doctest::Approx(all.maxViolation).epsilon(1e-12));
    CHECK((kept.gradient - all.gradient).cwiseAbs().maxCoeff() <= 1e-9 * (1 + all.gradient.norm()));
    // A skipped pair reports its bound: never less than the true value, and still inactive.
    for (Eigen::Index c = 0; c < all.g.size(); ++c) {
      CHECK(kept.g[c] >= all.g[c] - 1e-12);
      if (kept.g[c] != doctest::Approx(all.g[c])) CHECK(kept.g[c] < 0);
    }
  }
}

TEST_CASE("k = 1 (velocities) plans too") {
  KinematicModel m = testarms::arm7();
  Specs specs = loadSpecs(kConfigs + "/reach_objA.yaml");
  specs.k = 1;
  specs.T = 40;
  Problem p(specs, m, startConfiguration(), testarms::referenceScene());
  Result r = solve(p, specs.solver);
  CHECK(rejectionReason(p, specs.solver, r) == "");
  CHECK(smallestDistance(m, r.trajectory, testarms::referenceScene()[2]) >= 0.03 - 1e-3);
}

TEST_CASE("broken specs name the file, the key and the line") {
  auto message = [](const std::string& yaml) {
    try {
      parseSpecs(yaml, "specs.yaml");
    } catch (const SpecsError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string ok = "T: 10\nduration: 1\nobjectives:\n  - { type: rest }\n";
  CHECK(message(ok) == "no error");
  CHECK(message("duration: 1\nobjectives: []\n").find("the KOMO specs file needs 'T'") != std::string::npos);
  CHECK(message(ok + "colour: red\n").rfind(
            "specs.yaml:5:1: the KOMO specs file has an unknown key 'colour'", 0) == 0);
  CHECK(message("T: ten\nduration: 1\nobjectives:\n  - { type: rest }\n") ==
        "specs.yaml:1:4: T must be an integer in [2, 100000], not 'ten'");
  CHECK(message(ok + "k: 3\n").find("k must be 1 or 2") != std::string::npos);
  CHECK(message("T: 10\nduration: 1\nobjectives:\n  - { type: reach, frame: endeff }\n")
            .find("specs.yaml:4:5: objectives[0] needs 'target'") !=
        std::string::npos);
  CHECK(message(ok + "constraints:\n  - { type: collision, margin: [1] }\n")
            .find("constraints[0].margin must be a number") != std::string::npos);
  CHECK(message("T: [1\n").find("YAML syntax error") != std::string::npos);
  try {
    loadSpecs(kConfigs + "/broken.yaml");
    FAIL("broken.yaml loaded");
  } catch (const SpecsError& e) {
    CHECK(e.key() == "T");
    CHECK(std::string(e.what()).find("broken.yaml:3") != std::string::npos);
  }
  CHECK_THROWS_AS(loadSpecs(kConfigs + "/does_not_exist.yaml"), SpecsError);
}

TEST_CASE("specs naming an unknown frame or object are rejected with the key") {
  KinematicModel m = testarms::arm7();
  Specs specs = loadSpecs(kConfigs + "/reach_objA.yaml");
  specs.reach[0].frame = "gripper";
  try {
    Problem p(specs, m, startConfiguration(), testarms::referenceScene());
    FAIL("accepted an unknown frame");
  } catch (const SpecsError& e) {
    CHECK(e.key() == "objectives[0].frame");
  }
  specs = loadSpecs(kConfigs + "/reach_objA.yaml");
  specs.reach[0].targetObject = "objB";
  CHECK_THROWS_AS(Problem(specs, m, startConfiguration(), testarms::referenceScene()), SpecsError);
}

TEST_CASE("the trajectory file has the documented format at full precision") {
  const Solved& s = reachObjA();
  const std::string path = "test_komo_trajectory.dat";
  writeTrajectory(path, s.model.jointNames(), s.result.trajectory, s.problem.tau);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  CHECK(line == "# relact trajectory v1");
  std::getline(in, line);
  CHECK(line == "# joints: joint1 joint2 joint3 joint4 joint5 joint6 joint7");
  int rows = 0;
  double lastT = -1;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double t;
    row >> t;
    CHECK(t > lastT);
    CHECK(t == doctest::Approx(rows * s.problem.tau));
    lastT = t;
    for (int j = 0; j < 7; ++j) {
      double q;
      row >> q;
      CHECK(q == s.result.trajectory(j, rows));  // exact: %.17g round-trips
    }
    ++rows;
  }
  CHECK(rows == s.specs.T + 1);
  std::remove(path.c_str());
}

TEST_CASE("a floating-base robot is planned with its base where it stands") {
  // planar2 on a free base (link "pelvis"): the base pose is state, not part of q.
  KinematicJoint free;
  free.name = "free";
  free.type = JointType::Floating;
  free.parentLink = 0;
  free.childLink = 1;
  std::vector<KinematicJoint> joints = {
      free, testarms::revolute("j1", 1, 2, testarms::transform(0, 0, 0), 3.0),
      testarms::revolute("j2", 2, 3, testarms::transform(0.5, 0, 0), 3.0)};
  KinematicModel model({"world", "pelvis", "link1", "link2"}, joints,
                       {{3, {0, 0, 0}, {0.4, 0, 0}, 0.05}}, Eigen::Isometry3d::Identity());
  model.addFrame("tip", 3, testarms::transform(0.4, 0, 0));
  REQUIRE(model.dof() == 2);
  const std::string yaml(R"(T: 40
duration: 2.0
objectives:
  - { type: reach, frame: tip, target: [2.3, 1.6, 0.5], time: [1.0, 1.0], weight: 100 }
)");
  const Specs specs = parseSpecs(yaml, "floating.yaml");
  Problem problem(specs, model, Eigen::Vector2d(0.1, 0.2), {});
  problem.floatingBase = testarms::transform(2, 1, 0.5);  // the base stands at (2, 1, 0.5)
  const Result r = solve(problem, specs.solver);
  REQUIRE(r.status == Status::Converged);
  CHECK(rejectionReason(problem, specs.solver, r).empty());
  KinematicData data = model.createData();
  data.floatingBase = problem.floatingBase;
  model.forwardKinematics(r.trajectory.col(specs.T), data);
  CHECK((model.framePose(data, model.frameId("tip")).translation() -
         Eigen::Vector3d(2.3, 1.6, 0.5)).norm() < 0.01);
}
