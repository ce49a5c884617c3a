// docs/sdk.md's kinematics example (docs/examples/FramePosition.cpp), built as a plugin and run
// on the shipped arm: the frame it reports is where the arm's geometry puts it.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <string>

using relact::testing::Harness;
using relact::testing::HarnessOptions;

namespace {
Harness arm(const std::string& q0) {
  HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return Harness(
      "kernel: { rate_hz: 100 }\n"
      "world:\n  robot:\n    urdf: robots/arm7.urdf\n    q0: " +
          q0 +
          "\n"
          "    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }\n",
      {FRAMEPOSITION_PLUGIN}, o);
}
}  // namespace

TEST_CASE("FramePosition reports the end effector of the straight arm above its base") {
  Harness h = arm("[0, 0, 0, 0, 0, 0, 0]");
  h.fact("(FramePosition endeff)");
  REQUIRE(h.runUntil("(conv FramePosition endeff)", 0.1));
  const auto facts = h.query("(position endeff)");
  REQUIRE(facts.size() == 1);
  // Straight up: x = y = 0; z is the sum of the joint origins in arm7.urdf (0.1575 + 0.2025 +
  // 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081 = 1.261) plus the alias's 0.1.
  CHECK(facts.front() == "(position endeff){ pos=[0, 0, 1.361] }");
}

TEST_CASE("FramePosition names an unknown frame and refuses parameters") {
  Harness h = arm("[0, -0.4, 0, -2.0, 0, 1.6, 0.8]");
  CHECK(h.startError("(FramePosition wrist)") == "FramePosition: the robot has no frame 'wrist'");
  CHECK(h.startError("(FramePosition endeff){ rate=1 }").find("takes no parameters") !=
        std::string::npos);
}
