// Dynamics of the simulated world: pendulum period, free fall, the joint driver, joint limits,
// and thread-safe reading of the state.
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "WorldTestUtil.h"
#include "world/JointDriver.h"
#include "world/SimbodyRobot.h"

using namespace relact;
using namespace relact::internal;
using relact::test::TempFile;

namespace {

constexpr double kG = 9.81;

/// A pendulum: a 1 kg bob 0.5 m below a pin about y, plus a small central inertia.
const char* kPendulumUrdf = R"(<robot name="pendulum">
  <link name="pivot"/>
  <joint name="swing" type="revolute"><parent link="pivot"/><child link="bob"/>
    <origin xyz="0 0 2"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <link name="bob">
    <inertial><origin xyz="0 0 -0.5"/><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>)";

WorldSpec pendulumWorld(const std::string& urdf, IntegratorType integrator, double q0) {
  WorldSpec spec;
  spec.robot = RobotSpec{};
  spec.robot->urdfPath = urdf;
  spec.robot->q0 = Eigen::VectorXd::Constant(1, q0);
  spec.robot->driver.enabled = false;
  spec.simulation.integrator = integrator;
  spec.simulation.accuracy = 1e-9;
  return spec;
}

/// Mean period from upward zero crossings of q, interpolated between 1 ms samples.
double measurePeriod(SimWorld& world, double duration) {
  std::vector<double> crossings;
  double previousQ = world.robot()->state().q[0], previousT = 0;
  for (int k = 1; k <= static_cast<int>(duration * 1000); ++k) {
    world.advanceTo(k * 1e-3);
    const RobotState s = world.robot()->state();
    if (previousQ < 0 && s.q[0] >= 0)
      crossings.push_back(previousT + (s.time - previousT) * (-previousQ) / (s.q[0] - previousQ));
    previousQ = s.q[0];
    previousT = s.time;
  }
  REQUIRE(crossings.size() >= 3);
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

WorldSpec armWorld(const std::string& robot, const Eigen::VectorXd& q0) {
  WorldSpec spec;
  spec.robot = RobotSpec{};
  spec.robot->urdfPath = relact::test::robotPath(robot);
  spec.robot->q0 = q0;
  spec.floor = false;  // planar2 swings below its base, through where the floor would be
  return spec;
}

}  // namespace

TEST_SUITE("world.dynamics") {
  TEST_CASE("the driver's M(q) a + g(q) equals Simbody's multiplyByM plus the gravity torques") {
    // Robots with pins, a planar base, a slider, mimic couplers and a free base, beside a free
    // block (whose mobilities the driver must leave alone), at random q and u.
    for (const std::string urdf : {"arm7.urdf", "mobile_manipulator.urdf", "humanoid.urdf"}) {
      CAPTURE(urdf);
      const RobotDescription description = loadRobotDescription(test::robotPath(urdf));
      SimTK::MultibodySystem system;
      SimTK::SimbodyMatterSubsystem matter(system);
      SimTK::GeneralForceSubsystem forces(system);
      SimTK::Force::Gravity gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
      const SimbodyRobot robot =
          addRobotToSimbody(matter, forces, description, Eigen::Isometry3d::Identity());
      SimTK::MobilizedBody::Free(
          matter.updGround(), SimTK::Transform(SimTK::Vec3(1, 0, 0)),
          SimTK::Body::Rigid(SimTK::MassProperties(0.1, SimTK::Vec3(0), SimTK::Inertia(1e-4))),
          SimTK::Transform());
      const int dof = static_cast<int>(robot.coordinates.size());
      JointDriverData data;
      data.lower = Eigen::VectorXd::Constant(dof, -10);
      data.upper = Eigen::VectorXd::Constant(dof, 10);
      data.effort = Eigen::VectorXd::Constant(dof, std::numeric_limits<double>::infinity());
      data.damping = Eigen::VectorXd::Zero(dof);
      data.qRef = Eigen::VectorXd::Random(dof);
      data.qdotRef = Eigen::VectorXd::Random(dof);
      data.applied = Eigen::VectorXd::Zero(dof);
      SimTK::Force::Custom(forces, new JointDriver(matter, gravity, robot, data));
      SimTK::State state = system.realizeTopology();
      system.realize(state, SimTK::Stage::Time);
      std::mt19937 random(7);
      std::uniform_real_distribution<double> uniform(-0.8, 0.8);
      for (int i = 0; i < state.getNQ(); ++i) state.updQ()[i] = uniform(random);
      for (int i = 0; i < state.getNU(); ++i) state.updU()[i] = uniform(random);
      matter.normalizeQuaternions(state);
      system.realize(state, SimTK::Stage::Dynamics);
      SimTK::Vector a(state.getNU(), 0.0), Ma, g;
      for (int i = 0; i < dof; ++i) {
        const int u = robot.uIndex(state, i);
        const double q = robot.coordinates[i].getOneQ(state, robot.mobility[i]);
        a[u] =
            data.spec.kp * (data.qRef[i] - q) + data.spec.kd * (data.qdotRef[i] - state.getU()[u]);
      }
      matter.multiplyByM(state, a, Ma);
      matter.multiplyBySystemJacobianTranspose(state, gravity.getBodyForces(state), g);
      for (int i = 0; i < dof; ++i) {
        const int u = robot.uIndex(state, i);
        CAPTURE(i);
        CHECK(data.applied[i] == doctest::Approx(Ma[u] - g[u]).epsilon(1e-9).scale(1));
      }
    }
  }

  TEST_CASE("the shipped robots load without a warning about their own URDF") {
    const std::vector<std::pair<std::string, std::string>> robots = {
        {"arm7.urdf", "[0, -0.4, 0, -2.0, 0, 1.6, 0.8]"},
        {"arm7.urdf", "[0, 0, 0, 0, 0, 0, 0]"},
        {"planar2.urdf", "[0, 0]"}};
    for (const auto& [file, q0] : robots) {
      CAPTURE(file);
      auto world = SimWorld::create(relact::test::parseWorld(
          "robot:\n  urdf: " + relact::test::robotPath(file) + "\n  q0: " + q0 + "\n"));
      CHECK(world->warnings() == std::vector<std::string>{});
    }
  }

  TEST_CASE("a pendulum swings with the analytic period") {
    const TempFile urdf("pendulum.urdf", kPendulumUrdf);
    const double amplitude = 0.1, m = 1, L = 0.5, I = 0.001 + m * L * L;
    // Small-amplitude period with the first two finite-amplitude corrections.
    const double period = 2 * M_PI * std::sqrt(I / (m * kG * L)) *
                          (1 + amplitude * amplitude / 16 + 11 * std::pow(amplitude, 4) / 3072);
    for (IntegratorType integrator :
         {IntegratorType::RungeKuttaMerson, IntegratorType::SemiExplicitEuler}) {
      auto world = SimWorld::create(pendulumWorld(urdf.path(), integrator, amplitude));
      const double measured = measurePeriod(*world, 6.0);
      CAPTURE(static_cast<int>(integrator));
      CHECK(measured == doctest::Approx(period).epsilon(1e-4));
      // Energy-conserving: the amplitude stays (no stop, no damping, no driver).
      CHECK(std::abs(world->robot()->state().q[0]) <= amplitude + 1e-3);
    }
  }

  TEST_CASE("a free object falls freely") {
    for (IntegratorType integrator :
         {IntegratorType::RungeKuttaMerson, IntegratorType::SemiExplicitEuler}) {
      WorldSpec spec = relact::test::parseWorld(
          "objects:\n  - { name: ball, shape: sphere, radius: 0.1, pos: [1, 2, 10] }\n");
      spec.simulation.integrator = integrator;
      spec.simulation.accuracy = 1e-9;
      auto world = SimWorld::create(spec);
      world->advanceTo(1.0);
      CHECK(world->time() == doctest::Approx(1.0));
      const Eigen::Vector3d p = world->object("ball")->pose.translation();
      const double exact = 10 - kG / 2;
      // RK-Merson is exact for constant acceleration; semi-explicit Euler is first order:
      // z_n = z0 - g t^2 / 2 - g h t / 2.
      const double tolerance = integrator == IntegratorType::RungeKuttaMerson ? 1e-9 : kG * 1e-3;
      CHECK(std::abs(p.z() - exact) < tolerance);
      CHECK(p.x() == doctest::Approx(1));
      CHECK(p.y() == doctest::Approx(2));
    }
  }

  TEST_CASE("the driver holds a pose against gravity and follows a new reference") {
    Eigen::VectorXd q0(7);
    q0 << 0, 0.6, 0, -1.2, 0, 0.9, 0;
    auto world = SimWorld::create(armWorld("arm7.urdf", q0));
    Robot& robot = *world->robot();
    world->advanceTo(1.0);
    CHECK((robot.state().q - q0).cwiseAbs().maxCoeff() < 1e-4);
    // Gravity compensation carries the load: shoulder torque well above zero.
    CHECK(std::abs(robot.state().tau[1]) > 5);
    Eigen::VectorXd target(7);
    target << 0.5, 0.3, -0.4, -1.6, 0.3, 0.5, 0.8;
    robot.setReference(target, Eigen::VectorXd());
    world->advanceTo(3.0);
    const RobotState s = robot.state();
    CHECK((s.q - target).cwiseAbs().maxCoeff() < 1e-3);
    CHECK(s.qdot.cwiseAbs().maxCoeff() < 1e-2);
    CHECK(s.time == doctest::Approx(3.0));
    for (int i = 0; i < 7; ++i) CHECK(std::abs(s.tau[i]) <= robot.model().effortLimits()[i] + 1e-9);
    CHECK(robot.reference().first == target);
  }

  TEST_CASE("the driver follows a velocity reference") {
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2);
    auto world = SimWorld::create(armWorld("planar2.urdf", q0));
    Robot& robot = *world->robot();
    // A ramp q(t) = 0.5 t, commanded with its velocity: the error stays small throughout.
    double worst = 0;
    for (int k = 1; k <= 1000; ++k) {
      const double t = k * 1e-3;
      robot.setReference(Eigen::VectorXd::Constant(2, 0.5 * t), Eigen::VectorXd::Constant(2, 0.5));
      world->advanceTo(t);
      if (t > 0.2) worst = std::max(worst, (robot.state().q.array() - 0.5 * t).abs().maxCoeff());
    }
    CHECK(worst < 5e-3);
    CHECK(robot.state().qdot[0] == doctest::Approx(0.5).epsilon(0.02));
  }

  TEST_CASE("torques never exceed the URDF's effort limits") {
    auto world = SimWorld::create(armWorld("planar2.urdf", Eigen::VectorXd::Zero(2)));
    world->robot()->setReference(Eigen::Vector2d(2.0, -2.0), Eigen::VectorXd());
    world->advanceTo(0.01);
    const RobotState s = world->robot()->state();
    CHECK(std::abs(s.tau[0]) == doctest::Approx(60));  // saturated by the big step
    CHECK(std::abs(s.tau[1]) == doctest::Approx(25));
  }

  TEST_CASE("joint limits hold a falling arm without driver") {
    // planar2 starts horizontal and falls; the shoulder's limit (2.8 rad) is before the
    // bottom of the swing (pi).
    WorldSpec spec = armWorld("planar2.urdf", Eigen::VectorXd::Zero(2));
    spec.robot->driver.enabled = false;
    auto world = SimWorld::create(spec);
    double highest = 0;
    for (int k = 1; k <= 3000; ++k) {
      world->advanceTo(k * 1e-3);
      highest = std::max(highest, world->robot()->state().q[0]);
    }
    CHECK(highest > 2.7);         // it did reach the stop ...
    CHECK(highest < 2.8 + 0.05);  // ... and the stop held it
  }

  TEST_CASE("a reference beyond a joint limit stops at the limit") {
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7);
    auto world = SimWorld::create(armWorld("arm7.urdf", q0));
    Eigen::VectorXd target = q0;
    target[3] = -3.0;  // joint4's limit is -2.0944
    world->robot()->setReference(target, Eigen::VectorXd());
    double lowest = 0;
    for (int k = 1; k <= 3000; ++k) {
      world->advanceTo(k * 1e-3);
      lowest = std::min(lowest, world->robot()->state().q[3]);
    }
    CHECK(lowest > -2.0944 - 1e-3);
    CHECK(world->robot()->state().q[3] == doctest::Approx(-2.0944).epsilon(1e-3));
  }

  TEST_CASE("setReference checks its sizes") {
    auto world = SimWorld::create(armWorld("planar2.urdf", Eigen::VectorXd::Zero(2)));
    CHECK_THROWS_AS(world->robot()->setReference(Eigen::VectorXd::Zero(3), Eigen::VectorXd()),
                    std::invalid_argument);
    CHECK_THROWS_AS(
        world->robot()->setReference(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(1)),
        std::invalid_argument);
  }

  TEST_CASE("worker threads read consistent snapshots while the kernel thread advances") {
    auto world = SimWorld::create(armWorld("arm7.urdf", Eigen::VectorXd::Zero(7)));
    std::atomic<bool> stop{false};
    std::atomic<int> bad{0}, reads{0};
    std::vector<std::thread> workers;
    for (int w = 0; w < 2; ++w) {
      workers.emplace_back([&] {
        double lastTime = 0;
        while (!stop) {
          const RobotState s = world->robot()->state();
          if (s.q.size() != 7 || s.qdot.size() != 7 || s.tau.size() != 7 || s.time < lastTime)
            ++bad;
          lastTime = s.time;
          Eigen::VectorXd ref = Eigen::VectorXd::Constant(7, 0.1 * std::sin(s.time));
          world->robot()->setReference(ref, Eigen::VectorXd());
          (void)world->contacts();
          ++reads;
        }
      });
    }
    for (int k = 1; k <= 500; ++k) world->advanceTo(k * 1e-2 / 5);
    stop = true;
    for (std::thread& t : workers) t.join();
    CHECK(bad == 0);
    CHECK(reads > 0);
    CHECK(world->time() == doctest::Approx(1.0));
  }

  TEST_CASE("advanceTo never goes back in time and a world without robot has none") {
    auto world = SimWorld::create(WorldSpec{});
    CHECK(world->robot() == nullptr);
    world->advanceTo(0.5);
    world->advanceTo(0.2);
    CHECK(world->time() == doctest::Approx(0.5));
  }
}
