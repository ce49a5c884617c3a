#pragma once
// The scene the sensor suites share: the 7-DOF arm, a table, a free box resting on it, a fixed
// crate standing on it and a fixed ball in the air.
#include <relact/testing/Harness.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sensortest {

inline std::string scenario(const std::string& extra = "") {
  return "kernel: { rate_hz: 100 }\n"
         "world:\n"
         "  robot:\n"
         "    urdf: robots/arm7.urdf\n"
         "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
         "    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }\n"
         "  objects:\n"
         "    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0], fixed: true }\n"
         "    - { name: objA,  shape: box, size: [0.06, 0.06, 0.06], pos: [0.6, 0.25, 0.055] }\n"
         "    - { name: crate, shape: box, size: [0.1, 0.1, 0.1], pos: [0.4, -0.25, 0.075], "
         "fixed: true }\n"
         "    - { name: ball,  shape: sphere, radius: 0.03, pos: [0.3, 0.3, 0.3], fixed: true }\n" +
         extra;
}

inline relact::testing::HarnessOptions options() {
  relact::testing::HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return o;
}

/// The numbers of parameter `key` in a printed fact: "(pose a){ pos=[1,2,3] }" -> {1, 2, 3}.
inline std::vector<double> arrayParam(const std::string& fact, const std::string& key) {
  std::vector<double> out;
  auto at = fact.find(key + "=[");
  if (at == std::string::npos) return out;
  at += key.size() + 2;
  const auto end = fact.find(']', at);
  std::string list = fact.substr(at, end - at);
  for (char& c : list)
    if (c == ',') c = ' ';
  std::size_t used = 0;
  for (std::string rest = list; !rest.empty(); rest = rest.substr(used)) {
    rest.erase(0, rest.find_first_not_of(' '));
    if (rest.empty()) break;
    out.push_back(std::stod(rest, &used));
  }
  return out;
}

/// The position in the (pose NAME) fact, or an empty vector when there is none.
inline Eigen::VectorXd posePosition(const relact::testing::Harness& h, const std::string& name) {
  const auto facts = h.query("(pose " + name + ")");
  if (facts.empty()) return {};
  const std::vector<double> v = arrayParam(facts.front(), "pos");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

inline std::string firstFact(const relact::testing::Harness& h, const std::string& pattern) {
  const auto facts = h.query(pattern);
  return facts.empty() ? std::string() : facts.front();
}

}  // namespace sensortest
