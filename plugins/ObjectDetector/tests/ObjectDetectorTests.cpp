// ObjectDetector's suite: a real kernel (relact::testing::Harness) with the 7-DOF arm, a table
// and objects on and above it.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "SensorScene.h"

using relact::testing::Harness;
using sensortest::firstFact;
using sensortest::options;
using sensortest::posePosition;
using sensortest::scenario;

namespace {

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// How many times a fact was added or updated (its parameters changed) in the timeline.
int additions(const Harness& h, const std::string& tuple, std::size_t from = 0) {
  int n = 0;
  const auto& t = h.timeline();
  for (std::size_t i = from; i < t.size(); ++i) n += startsWith(t[i], "+ " + tuple);
  return n;
}

std::string errorMessage(const Harness& h) { return firstFact(h, "(error ObjectDetector)"); }

}  // namespace

TEST_CASE("every world object appears with its exact pose when there is no noise") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector){ noise=0 }");
  h.tick();
  CHECK(h.isTrue("(running ObjectDetector)"));
  for (const char* name : {"table", "objA", "crate", "ball"}) {
    INFO(name);
    CHECK(h.isTrue(std::string("(object ") + name + ")"));
  }
  const Eigen::VectorXd crate = posePosition(h, "crate");
  REQUIRE(crate.size() == 3);
  CHECK(crate[0] == 0.4);
  CHECK(crate[1] == -0.25);
  CHECK(crate[2] == 0.075);
  // The free box is where the simulation has it, to the last digit.
  const Eigen::Vector3d objA = h.world()->object("objA")->pose.translation();
  CHECK(posePosition(h, "objA").isApprox(objA, 1e-15));
}

TEST_CASE("(on X Y) holds for objects resting on the table, and only for them") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector)");
  h.runFor(0.5);  // the free box has settled onto the table
  CHECK(h.isTrue("(on objA table)"));
  CHECK(h.isTrue("(on crate table)"));
  CHECK_FALSE(h.isTrue("(on ball table)"));  // 27 cm above it
  CHECK_FALSE(h.isTrue("(on table objA)"));
  CHECK(h.query("(on ?x ?y)").size() == 2);
  // Settling on the table's contact did not make it flicker, nor does resting there.
  h.runFor(2.0);
  CHECK(additions(h, "(on objA table)") == 1);
  CHECK(h.isTrue("(on objA table)"));
}

TEST_CASE("the detector owns the (on X Y) of its objects: a stale one written by hand goes") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(on ball table)");
  h.fact("(on ball crate)");
  h.fact("(ObjectDetector){ objects=\"ball table\" }");
  h.tick();
  CHECK_FALSE(h.isTrue("(on ball table)"));
  CHECK(h.isTrue("(on ball crate)"));  // crate is not detected: not the detector's business
}

TEST_CASE("objects= restricts what is detected, and (on X Y) to detected objects") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector){ objects=\"objA, table\" }");
  h.runFor(0.3);
  CHECK(h.isTrue("(object objA)"));
  CHECK(h.isTrue("(object table)"));
  CHECK_FALSE(h.isTrue("(object crate)"));
  CHECK(h.query("(pose crate)").empty());
  CHECK(h.isTrue("(on objA table)"));
  CHECK_FALSE(h.isTrue("(on crate table)"));
}

TEST_CASE("a scripted move lifts the boxes off the table: (on X table) goes, and comes back") {
  Harness h(scenario("events:\n"
                     "  - { at: 1.0, move: crate, to: [0.4, -0.25, 0.4] }\n"
                     "  - { at: 2.0, move: crate, to: [0.4, -0.25, 0.075] }\n"
                     "  - { at: 3.0, move: objA,  to: [0.6, 0.25, 0.3] }\n"),
            {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector){ rate=20 }");
  h.runFor(0.9);
  REQUIRE(h.isTrue("(on crate table)"));
  REQUIRE(h.isTrue("(on objA table)"));
  h.runFor(0.2);  // past the move and at least one update
  CHECK_FALSE(h.isTrue("(on crate table)"));
  CHECK(posePosition(h, "crate")[2] == doctest::Approx(0.4));
  CHECK(h.isTrue("(on objA table)"));
  h.runFor(1.0);
  CHECK(h.isTrue("(on crate table)"));
  // objA is free: placed in the air at rest at t=3, it falls back onto the table.
  h.runFor(1.0);
  CHECK_FALSE(h.isTrue("(on objA table)"));
  CHECK(posePosition(h, "objA")[2] > 0.2);
  CHECK(h.runUntil("(on objA table)", 1.5));
}

TEST_CASE("pose noise has the requested standard deviation and no bias") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector){ rate=100 noise=0.002 seed=7 objects=\"crate\" }");
  const Eigen::Vector3d truth(0.4, -0.25, 0.075);
  const int n = 600;
  Eigen::MatrixXd samples(3, n);
  for (int i = 0; i < n; ++i) {
    h.tick();
    const Eigen::VectorXd p = posePosition(h, "crate");
    REQUIRE(p.size() == 3);
    samples.col(i) = p - truth;
  }
  for (int axis = 0; axis < 3; ++axis) {
    INFO("axis " << axis);
    const double mean = samples.row(axis).mean();
    const double sd = std::sqrt((samples.row(axis).array() - mean).square().sum() / (n - 1));
    // sd of the sample mean 0.002/sqrt(600) = 8e-5; of the sample sd about 6e-5.
    CHECK(std::abs(mean) < 4e-4);
    CHECK(sd > 0.0017);
    CHECK(sd < 0.0023);
  }
  // Every update draws anew: no two consecutive samples are equal.
  for (int i = 1; i < n; ++i) REQUIRE(samples.col(i) != samples.col(i - 1));
}

TEST_CASE("the noise is the same for the same seed and differs for another seed") {
  auto run = [](const std::string& seed) {
    Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
    h.fact("(ObjectDetector){ rate=50 noise=0.01 seed=" + seed + " }");
    std::vector<std::string> poses;
    for (int i = 0; i < 40; ++i) {
      h.tick();
      poses.push_back(firstFact(h, "(pose ball)"));
    }
    return poses;
  };
  const auto a = run("3");
  CHECK(a == run("3"));
  CHECK(a != run("4"));
}

TEST_CASE("poses are updated `rate` times a second") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector){ rate=10 noise=0.001 }");
  h.tick(50);
  const std::size_t from = h.timeline().size();
  h.tick(100);  // one second
  CHECK(additions(h, "(pose crate)", from) == 10);
  CHECK(additions(h, "(object crate)") == 1);  // asserted once
}

TEST_CASE("removing the detector's fact removes every fact it asserted") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(marker)");
  h.fact("(ObjectDetector){ noise=0.001 }");
  h.runFor(0.5);
  REQUIRE(h.isTrue("(on objA table)"));
  REQUIRE(h.isTrue("(pose objA)"));
  h.fact("(ObjectDetector)!");
  h.tick();
  CHECK(h.facts() == std::vector<std::string>{"(marker)"});
}

TEST_CASE("new parameters restart the detector without dropping its facts") {
  Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
  h.fact("(ObjectDetector){ noise=0 }");
  h.runFor(0.5);
  REQUIRE(h.isTrue("(on objA table)"));
  const std::size_t from = h.timeline().size();
  h.fact("(ObjectDetector){ noise=0.001 }");
  h.runFor(0.5);
  CHECK(h.isTrue("(running ObjectDetector)"));
  for (std::size_t i = from; i < h.timeline().size(); ++i) {
    INFO(h.timeline()[i]);
    CHECK_FALSE(startsWith(h.timeline()[i], "- (on "));
    CHECK_FALSE(startsWith(h.timeline()[i], "- (object "));
  }
  CHECK(additions(h, "(pose crate)", from) > 0);  // noisy now
}

TEST_CASE("bad parameters are errors naming the parameter") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"rate=-1", "parameter rate must be a number > 0"},
      {"rate=\"fast\"", "parameter rate must be a number, got \\\"fast\\\" (a string)"},
      {"rate=[10]", "parameter rate must be a number, got [10] (an array)"},
      {"noise=-0.1", "parameter noise must be a standard deviation >= 0"},
      {"seed=1.5", "parameter seed must be an integer >= 0"},
      {"on_tol=0", "parameter on_tol must be a number > 0"},
      {"objects=3", "parameter objects must be a string, got 3 (a number)"},
      {"objects=\"objA nothing\"", "parameter objects names 'nothing', which is not a world"},
      {"objects=\"\"", "parameter objects names nothing"},
      {"nosie=0.1", "unknown parameter nosie=0.1; did you mean noise?"},
  };
  for (const auto& [param, message] : cases) {
    INFO(param);
    Harness h(scenario(), {OBJECTDETECTOR_PLUGIN}, options());
    h.fact("(ObjectDetector){ " + param + " }");
    h.tick();
    CHECK(errorMessage(h).find("ObjectDetector: " + message) != std::string::npos);
    CHECK(h.query("(object ?x)").empty());
  }
}

TEST_CASE("a scenario without a world is an error") {
  Harness h("kernel: { rate_hz: 100 }\n", {OBJECTDETECTOR_PLUGIN});
  h.fact("(ObjectDetector)");
  h.tick();
  CHECK(errorMessage(h).find("the scenario has no world") != std::string::npos);
}
