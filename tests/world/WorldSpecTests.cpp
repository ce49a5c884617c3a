// parseWorldSpec: the `world:` section of a scenario, defaults, and errors with file and line.
#include <doctest/doctest.h>

#include "WorldTestUtil.h"
#include "common/InputError.h"

using namespace relact;
using namespace relact::internal;
using relact::test::parseWorld;

namespace {

/// Parses and expects an InputError on `line` whose message contains `text`.
void expectError(const std::string& yaml, int line, const std::string& text) {
  try {
    parseWorld(yaml, "/scenes/bad.yaml");
    FAIL("no error for: " << yaml);
  } catch (const InputError& e) {
    CAPTURE(e.what());
    CHECK(e.file() == "/scenes/bad.yaml");
    CHECK(e.line() == line);
    CHECK(e.message().find(text) != std::string::npos);
  }
}

}  // namespace

TEST_SUITE("world.spec") {
  TEST_CASE("the SPEC §8 example parses, with paths relative to the scenario") {
    const WorldSpec spec = parseWorld(R"(
robot:
  urdf: robots/arm7.urdf
  q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
  frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
objects:
  - { name: table,    shape: box,    size: [1.2, 0.8, 0.05], pos: [0.5, 0, 0.0],    fixed: true }
  - { name: objA,     shape: sphere, radius: 0.03,           pos: [0.55, 0.25, 0.055] }
  - { name: obstacle, shape: box,    size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175],  fixed: true }
  - { name: can,      shape: cylinder, radius: 0.03, length: 0.1, pos: [0, 0.5, 0.1], mass: 0.2 }
)",
                                      "/scenes/demo/scene.yaml");
    REQUIRE(spec.robot);
    CHECK(spec.robot->urdfPath == "/scenes/demo/robots/arm7.urdf");
    CHECK(spec.robot->q0.size() == 7);
    CHECK(spec.robot->q0[3] == doctest::Approx(-2.0));
    CHECK(spec.robot->q0Where.line == 4);
    REQUIRE(spec.robot->frames.size() == 1);
    CHECK(spec.robot->frames[0].name == "endeff");
    CHECK(spec.robot->frames[0].link == "link7");
    CHECK(spec.robot->frames[0].pos.z() == doctest::Approx(0.1));
    CHECK(spec.robot->driver.enabled);
    REQUIRE(spec.objects.size() == 4);
    CHECK(spec.objects[0].info.fixed);
    CHECK(spec.objects[0].info.shape.type == ShapeType::Box);
    CHECK(spec.objects[0].info.shape.size.x() == doctest::Approx(1.2));
    CHECK_FALSE(spec.objects[1].info.fixed);  // free unless `fixed: true`
    CHECK(spec.objects[1].info.pose.translation().z() == doctest::Approx(0.055));
    CHECK(spec.objects[1].mass ==
          doctest::Approx(1000 * 4.0 / 3 * 3.14159265 * 0.03 * 0.03 * 0.03));
    CHECK(spec.objects[3].mass == doctest::Approx(0.2));
    CHECK(spec.objects[3].info.shape.length == doctest::Approx(0.1));
    CHECK(spec.gravity == doctest::Approx(-9.81));
    CHECK(spec.simulation.integrator == IntegratorType::SemiExplicitEuler);
    CHECK(spec.simulation.step == doctest::Approx(1e-3));
  }

  TEST_CASE("an absent or empty world is a world without robot or objects") {
    const WorldSpec spec = parseWorldSpec(YAML::Node(), "s.yaml");
    CHECK_FALSE(spec.robot);
    CHECK(spec.objects.empty());
  }

  TEST_CASE("simulation, contact, driver and base settings") {
    const WorldSpec spec = parseWorld(R"(
gravity: -1.62
simulation: { integrator: rk_merson, step: 0.0005, accuracy: 1e-6 }
contact: { friction: 0.8, stiffness_scale: 0.5 }
robot:
  urdf: /abs/arm.urdf
  base: { pos: [1, 2, 3], rpy: [0, 0, 1.5707963267948966] }
  driver: { kp: 400, kd: 40, gravity_compensation: false }
)");
    CHECK(spec.gravity == doctest::Approx(-1.62));
    CHECK(spec.simulation.integrator == IntegratorType::RungeKuttaMerson);
    CHECK(spec.simulation.step == doctest::Approx(5e-4));
    CHECK(spec.contact.friction == doctest::Approx(0.8));
    CHECK(spec.robot->urdfPath == "/abs/arm.urdf");
    CHECK(spec.robot->basePose.translation().y() == doctest::Approx(2));
    CHECK((spec.robot->basePose.linear() * Eigen::Vector3d::UnitX()).y() == doctest::Approx(1));
    CHECK(spec.robot->driver.kp == doctest::Approx(400));
    CHECK_FALSE(spec.robot->driver.gravityCompensation);
  }

  TEST_CASE("unknown shape") {
    expectError("objects:\n  - { name: a, shape: cone, radius: 1 }\n", 2,
                "world.objects['a'].shape must be 'box', 'sphere' or 'cylinder', not 'cone'");
  }
  TEST_CASE("negative and zero sizes") {
    expectError("objects:\n  - { name: a, shape: sphere, radius: -0.1 }\n", 2, "positive");
    expectError("objects:\n  - name: a\n    shape: box\n    size: [1, 0, 1]\n", 4, "positive");
    expectError("objects:\n  - { name: a, shape: cylinder, radius: 0.1, length: -1 }\n", 2,
                "positive");
  }
  TEST_CASE("unknown keys, also keys of another shape") {
    expectError("objects:\n  - { name: a, shape: sphere, radius: 1, colour: red }\n", 2,
                "unknown key 'colour'");
    expectError("objects:\n  - { name: a, shape: box, size: [1, 1, 1], radius: 1 }\n", 2,
                "unknown key 'radius'");
    expectError("robot:\n  urdf: a.urdf\n  qzero: [1]\n", 3, "unknown key 'qzero'");
    expectError("gravity: -9.81\nphysics: {}\n", 2, "unknown key 'physics'");
  }
  TEST_CASE("wrong types and sizes") {
    expectError("objects:\n  - { name: a, shape: sphere, radius: big }\n", 2, "number");
    expectError("objects:\n  - { name: a, shape: box, size: [1, 1] }\n", 2, "3 numbers");
    expectError(
        "objects:\n  - { name: a, shape: sphere, radius: 1, pos: [0, 0, 0], fixed: maybe }\n", 2,
        "true or false");
    expectError("objects: { a: 1 }\n", 1, "list");
    expectError("robot:\n  q0: [0, 0]\n", 2, "world.robot needs 'urdf'");
    expectError("simulation: { integrator: verlet }\n", 1,
                "world.simulation.integrator must be 'semi_explicit_euler' or 'rk_merson'");
    expectError("simulation: { step: 0.01 }\n", 1, "1 kHz");
  }
  TEST_CASE("missing and duplicate names") {
    expectError("objects:\n  - { shape: sphere, radius: 1 }\n", 2,
                "world.objects[0] needs 'name'");
    expectError(
        "objects:\n  - { name: a, shape: sphere, radius: 1 }\n  - { name: a, shape: sphere, "
        "radius: 1 }\n",
        3, "duplicate object name 'a'");
  }
  TEST_CASE("q0 of the wrong size names the scenario line when the world is built") {
    const std::string yaml =
        "robot:\n  urdf: " + relact::test::robotPath("arm7.urdf") + "\n  q0: [0, 0, 0]\n";
    const WorldSpec spec = parseWorld(yaml, "/scenes/q0.yaml");
    try {
      SimWorld::create(spec);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == "/scenes/q0.yaml");
      CHECK(e.line() == 3);
      CHECK(e.message().find("7 joints") != std::string::npos);
    }
  }
  TEST_CASE("q0 outside a joint limit is an error") {
    const std::string yaml = "robot:\n  urdf: " + relact::test::robotPath("arm7.urdf") +
                             "\n  q0: [0, 0, 0, 2.5, 0, 0, 0]\n";
    CHECK_THROWS_WITH_AS(SimWorld::create(parseWorld(yaml)), doctest::Contains("joint4"),
                         InputError);
  }
  TEST_CASE("a bad URDF named by the scenario is an InputError naming the URDF") {
    CHECK_THROWS_WITH_AS(
        SimWorld::create(parseWorld("robot: { urdf: missing.urdf }\n", "/scenes/x.yaml")),
        doctest::Contains("/scenes/missing.urdf"), InputError);
  }
}
