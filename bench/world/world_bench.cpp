// Simulated seconds per wall second of arm7 under the joint driver at 1 kHz:
//   A  relact SimWorld, no objects          (advanceTo every 10 ms, as the kernel does)
//   B  bare Simbody loop of the same model  (same bodies, stops, gravity, the same semi-explicit
//      Euler update, and the same PD + gravity-compensation law as a minimal Force::Custom: no
//      locks, clamps, contact force or snapshots)
//   C  relact SimWorld with the SPEC §8 table, ball and obstacle (contact pairs active)
//   D  B stepped by Simbody's own SemiExplicitEulerIntegrator instead
//   E  issue 4's reference: a bare 7-pin chain under gravity, SemiExplicitEulerIntegrator
// then the arm beside 1, 5, 10 and 20 free blocks stacked on a table (time per step against
// the number of free objects; resting blocks fall asleep, docs/world.md), and the shipped blocks
// world with sleeping on and off.
// Rounds alternate A, B, C, D, E; the medians are reported.
// Usage: world_bench [rounds] [seconds] [free-objects (that part only)
//        | blocks-yaml [free | tb | awake] (configs/world/blocks.yaml alone, for a profiler;
//          `free` / `tb`: its blocks on a Free / a Translation and a Ball mobilizer whatever
//          sleeping would choose; `awake`: sleeping off)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "world/SimWorld.h"
#include "world/SimbodyRobot.h"
#include "world/UrdfRobot.h"

using namespace relact::internal;

namespace {

constexpr double kStep = 1e-3;
constexpr double kTick = 1e-2;  // the kernel's default 100 Hz spinner
constexpr double kKp = 2500, kKd = 100;

Eigen::VectorXd homePose() {
  Eigen::VectorXd q(7);
  q << 0, 0.5, 0, -1.2, 0, 0.9, 0;
  return q;
}

/// The reference an activity would stream: a slow sway of every joint around home.
Eigen::VectorXd reference(double t) {
  return homePose() + 0.3 * Eigen::VectorXd::Constant(7, std::sin(2 * M_PI * 0.25 * t));
}

double wallSeconds(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

WorldSpec armSpec(bool withObjects) {
  WorldSpec spec;
  spec.robot = RobotSpec{};
  spec.robot->urdfPath = std::string(RELACT_ROBOTS_DIR) + "/arm7.urdf";
  spec.robot->q0 = homePose();
  spec.simulation.step = kStep;
  if (!withObjects) return spec;
  auto add = [&](const std::string& name, relact::ShapeType type, Eigen::Vector3d size,
                 double radius, Eigen::Vector3d pos, bool fixed) {
    ObjectSpec o;
    o.info.name = name;
    o.info.shape.type = type;
    o.info.shape.size = size;
    o.info.shape.radius = radius;
    o.info.pose.translation() = pos;
    o.info.fixed = fixed;
    o.mass = 0.1;
    spec.objects.push_back(o);
  };
  add("table", relact::ShapeType::Box, {1.2, 0.8, 0.05}, 0, {0.5, 0, 0}, true);
  add("objA", relact::ShapeType::Sphere, {0, 0, 0}, 0.03, {0.55, 0.25, 0.055}, false);
  add("obstacle", relact::ShapeType::Box, {0.05, 0.3, 0.3}, 0, {0.5, 0, 0.175}, true);
  return spec;
}

double runRelact(bool withObjects, double seconds) {
  auto world = SimWorld::create(armSpec(withObjects));
  const auto start = std::chrono::steady_clock::now();
  for (double t = kTick; t <= seconds + 1e-9; t += kTick) {
    world->robot()->setReference(reference(t - kTick), Eigen::VectorXd());
    world->advanceTo(t);
  }
  return seconds / wallSeconds(start);
}

/// The arm beside `count` free 5 cm blocks of 0.1 kg, stacked four high in towers along y on
/// the table of configs/world/blocks.yaml.
WorldSpec blocksSpec(int count) {
  WorldSpec spec = armSpec(false);
  ObjectSpec table;
  table.info.name = "table";
  table.info.shape.type = relact::ShapeType::Box;
  table.info.shape.size = Eigen::Vector3d(0.8, 0.8, 0.05);
  table.info.pose.translation() = Eigen::Vector3d(0.7, 0, 0);
  spec.objects.push_back(table);
  for (int i = 0; i < count; ++i) {
    ObjectSpec block;
    block.info.name = "b" + std::to_string(i);
    block.info.shape.type = relact::ShapeType::Box;
    block.info.shape.size = Eigen::Vector3d::Constant(0.05);
    block.info.fixed = false;
    block.mass = 0.1;
    const int tower = i / 4, level = i % 4;
    block.info.pose.translation() =
        Eigen::Vector3d(0.55, -0.3 + 0.15 * tower, 0.0505 + 0.0505 * level);
    spec.objects.push_back(block);
  }
  return spec;
}

double median(std::vector<double> v);

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Simulated seconds per wall second and per CPU second of this thread (on a loaded machine
/// the second is what a free core would give).
/// The shipped blocks world (configs/world/blocks.yaml) when count < 0.
std::pair<double, double> runBlocks(int count, double seconds,
                                    FreeObjectMobilizer mobilizer = FreeObjectMobilizer::Automatic,
                                    bool sleep = true) {
  const std::string scene = std::string(RELACT_ROBOTS_DIR) + "/../world/blocks.yaml";
  WorldSpec spec =
      count >= 0 ? blocksSpec(count) : parseWorldSpec(YAML::LoadFile(scene)["world"], scene);
  spec.simulation.freeObjectMobilizer = mobilizer;
  spec.simulation.sleep = sleep;
  auto world = SimWorld::create(spec);
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = threadCpuSeconds();
  for (double t = kTick; t <= seconds + 1e-9; t += kTick) {
    world->robot()->setReference(reference(t - kTick), Eigen::VectorXd());
    world->advanceTo(t);
  }
  return {seconds / wallSeconds(start), seconds / (threadCpuSeconds() - cpuStart)};
}

/// Time per step against the number of free objects, rounds alternating over the counts.
void benchFreeObjects(int rounds, double seconds) {
  // 0: the baseline, arm and table; -1: blocks.yaml; -2: blocks.yaml with sleeping off.
  const std::vector<int> counts{0, 1, 5, 10, 20, -1, -2};
  std::vector<std::vector<double>> wall(counts.size()), cpu(counts.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const auto [w, c] = runBlocks(std::max(counts[i], -1), seconds,
                                    FreeObjectMobilizer::Automatic, counts[i] != -2);
      wall[i].push_back(w);
      cpu[i].push_back(c);
    }
  std::printf(
      "\nfree objects (5 cm blocks stacked four high on a table, arm7 swaying beside them),"
      " medians of %d rounds x %.0f s:\n",
      rounds, seconds);
  std::printf(
      "  free objects       wall: real-time factor  us/step   thread CPU: real-time factor"
      "  us/step   CPU per step / 0 objects\n");
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double w = median(wall[i]), c = median(cpu[i]);
    const std::string label = counts[i] >= 0    ? std::to_string(counts[i])
                              : counts[i] == -1 ? "blocks.yaml (12)"
                                                : "blocks.yaml (12) awake";
    std::printf("  %16s   %16.1f x  %7.1f   %26.1f x  %7.1f   %5.2f\n", label.c_str(), w, 1e3 / w,
                c, 1e3 / c, median(cpu[0]) / c);
  }
}

/// The same control law as relact's JointDriver, written the shortest way.
class BarePd : public SimTK::Force::Custom::Implementation {
 public:
  BarePd(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Force::Gravity& gravity,
         const SimbodyRobot& robot, const Eigen::VectorXd& qRef)
      : matter_(matter), gravity_(gravity), robot_(robot), qRef_(qRef) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility) const override {
    SimTK::Vector a(s.getNU(), 0.0), Ma, g;
    for (int i = 0; i < 7; ++i) a[i] = kKp * (qRef_[i] - s.getQ()[i]) + kKd * (0 - s.getU()[i]);
    matter_.multiplyByM(s, a, Ma);
    matter_.multiplyBySystemJacobianTranspose(s, gravity_.getBodyForces(s), g);
    for (int i = 0; i < 7; ++i) mobility[i] += Ma[i] - g[i];
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::Force::Gravity gravity_;
  const SimbodyRobot& robot_;
  const Eigen::VectorXd& qRef_;
};

/// The bare loop: the model built with plain Simbody calls (through the same builder, so the
/// bodies are identical), stepped either by Simbody's SemiExplicitEulerIntegrator or by the same
/// hand-rolled semi-explicit Euler update SimWorld uses.
double runBare(double seconds, bool simbodyIntegrator) {
  const RobotDescription description =
      loadRobotDescription(std::string(RELACT_ROBOTS_DIR) + "/arm7.urdf");
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  const SimbodyRobot robot =
      addRobotToSimbody(matter, forces, description, Eigen::Isometry3d::Identity());
  Eigen::VectorXd qRef = homePose();
  SimTK::Force::Custom(forces, new BarePd(matter, gravity, robot, qRef));
  SimTK::State state = system.realizeTopology();
  setConfiguration(state, robot, homePose());
  system.realize(state, SimTK::Stage::Position);
  tuneStops(matter, state, robot, kStep);
  SimTK::SemiExplicitEulerIntegrator integrator(system, kStep);
  if (simbodyIntegrator) integrator.initialize(state);
  SimTK::Vector qdot;
  const auto start = std::chrono::steady_clock::now();
  long long steps = 0;
  for (double t = kTick; t <= seconds + 1e-9; t += kTick) {
    qRef = reference(t - kTick);
    while ((steps + 1) * kStep <= t + 1e-12) {
      ++steps;
      if (simbodyIntegrator) {
        integrator.stepTo(static_cast<double>(steps) * kStep);
        continue;
      }
      system.realize(state, SimTK::Stage::Acceleration);
      state.updU() += kStep * state.getUDot();
      matter.multiplyByN(state, false, state.getU(), qdot);
      state.updQ() += kStep * qdot;
      state.updTime() = static_cast<double>(steps) * kStep;
    }
  }
  return seconds / wallSeconds(start);
}

/// The reference case quoted in issue 4: a bare chain of 7 pins under gravity only, stepped by
/// SemiExplicitEulerIntegrator at 1 ms. Run here to put this machine's speed next to that quote.
double runReferenceChain(double seconds) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  const SimTK::Body::Rigid body(
      SimTK::MassProperties(2, SimTK::Vec3(0, 0, 0.1), SimTK::Inertia(0.05)));
  SimTK::MobilizedBody parent = matter.updGround();
  for (int i = 0; i < 7; ++i) {
    const SimTK::Transform axisAlong(SimTK::Rotation(i % 2 ? SimTK::Pi / 2 : 0, SimTK::XAxis),
                                     SimTK::Vec3(0, 0, 0.2));
    parent = SimTK::MobilizedBody::Pin(parent, axisAlong, body, SimTK::Transform());
  }
  SimTK::State state = system.realizeTopology();
  state.updQ() = 0.3;
  SimTK::SemiExplicitEulerIntegrator integrator(system, kStep);
  integrator.initialize(state);
  const auto start = std::chrono::steady_clock::now();
  const long long steps = std::llround(seconds / kStep);
  for (long long k = 1; k <= steps; ++k) integrator.stepTo(static_cast<double>(k) * kStep);
  return seconds / wallSeconds(start);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 7;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;
  if (argc > 3 && std::string(argv[3]) == "blocks-yaml") {  // the shipped scene alone (profiling)
    const std::string variant = argc > 4 ? argv[4] : "";
    const FreeObjectMobilizer mobilizer = variant == "free" ? FreeObjectMobilizer::Free
                                          : variant == "tb"
                                              ? FreeObjectMobilizer::TranslationAndBall
                                              : FreeObjectMobilizer::Automatic;
    const bool sleep = variant != "awake";
    for (int r = 0; r < rounds; ++r)
      std::printf("blocks.yaml: %.1f x (CPU)\n", runBlocks(-1, seconds, mobilizer, sleep).second);
    return 0;
  }
  if (argc > 3 && std::string(argv[3]) == "free-objects") {  // that part alone
    benchFreeObjects(rounds, seconds);
    return 0;
  }
  std::vector<double> a, b, b2, c, e;
  for (int r = 0; r < rounds; ++r) {
    a.push_back(runRelact(false, seconds));
    b.push_back(runBare(seconds, false));
    c.push_back(runRelact(true, seconds));
    b2.push_back(runBare(seconds, true));
    e.push_back(runReferenceChain(seconds));
    std::printf("round %d: A %.1fx  B %.1fx  C %.1fx  D %.1fx  E %.1fx\n", r + 1, a.back(),
                b.back(), c.back(), b2.back(), e.back());
  }
  const double ma = median(a), mb = median(b), mc = median(c), md = median(b2), me = median(e);
  std::printf(
      "\narm7, joint driver every 1 ms step, semi-explicit Euler h = 1 ms, %d rounds x %.0f s"
      " simulated, medians (simulated s per wall s):\n",
      rounds, seconds);
  std::printf("  A relact SimWorld, no objects             %7.1f x  (%5.1f us per step)\n", ma,
              1e3 / ma);
  std::printf("  B bare Simbody, same model and stepper    %7.1f x  (%5.1f us per step)\n", mb,
              1e3 / mb);
  std::printf("  C relact SimWorld, table + ball + box     %7.1f x  (%5.1f us per step)\n", mc,
              1e3 / mc);
  std::printf("  D bare Simbody, SemiExplicitEulerIntegrator %5.1f x  (%5.1f us per step)\n", md,
              1e3 / md);
  std::printf(
      "  E bare 7-pin chain, gravity only, SimTK SemiExplicitEulerIntegrator (issue 4's"
      " reference, quoted there at 14 us)  %.1f x  (%5.1f us per step)\n",
      me, 1e3 / me);
  std::printf("  relact layer cost, A vs B (B/A - 1)       %7.1f %%\n", 100 * (mb / ma - 1));
  std::printf("  A relative to E                           %7.2f\n", ma / me);

  benchFreeObjects(rounds, seconds);
  return 0;
}
