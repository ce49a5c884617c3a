// The specs reader: every key is checked with the SDK's configuration reader, so unknown keys,
// wrong types and bad values are worded as in every other file and name the key path and the
// line and column.
#include "komo/Specs.h"

#include <relact/ConfigNode.h>

#include <fstream>
#include <sstream>

namespace relact::komo {

SpecsError::SpecsError(const std::string& file, int line, const std::string& key,
                       const std::string& what, int column)
    : relact::InputError(file, line, column, key.empty() ? what : key + ": " + what, key) {}

namespace {

Eigen::Vector3d vector3(const ConfigNode& node) {
  const std::vector<double> v = node.numbers(3);
  return {v[0], v[1], v[2]};
}

TimeWindow window(const ConfigNode& node) {
  const std::vector<double> v = node.numbers(2);
  if (!(0 <= v[0] && v[0] <= v[1] && v[1] <= 1))
    node.mustBe("[begin, end] with 0 <= begin <= end <= 1 (fractions of the duration)");
  return {v[0], v[1]};
}

ReachObjective parseReach(const ConfigNode& n) {
  n.checkKeys({"type", "frame", "target", "offset", "time", "weight", "tolerance"});
  n.require("frame", "the robot frame that reaches");
  n.require("target", "an object or [x, y, z]");
  ReachObjective r;
  r.line = n.line();
  r.frame = n["frame"].string();
  if (n["target"].isList())
    r.targetPoint = vector3(n["target"]);
  else
    r.targetObject = n["target"].string();
  if (n.has("offset")) r.offset = vector3(n["offset"]);
  if (n.has("time")) r.time = window(n["time"]);
  if (n.has("weight")) r.weight = n["weight"].positive();
  if (n.has("tolerance")) r.tolerance = n["tolerance"].positive();
  return r;
}

RestObjective parseRest(const ConfigNode& n) {
  n.checkKeys({"type", "time", "weight"});
  RestObjective r;
  if (n.has("time")) r.time = window(n["time"]);
  if (n.has("weight")) r.weight = n["weight"].positive();
  return r;
}

void parseObjectives(const ConfigNode& list, Specs& s) {
  for (const ConfigNode& n : list.items()) {
    n.require("type", "reach or rest");
    if (n["type"].choice({"reach", "rest"}) == "reach")
      s.reach.push_back(parseReach(n));
    else
      s.rest.push_back(parseRest(n));
  }
  if (s.reach.empty() && s.rest.empty()) list.mustBe("a list of at least one objective");
}

void parseConstraints(const ConfigNode& list, Specs& s) {
  for (const ConfigNode& n : list.items()) {
    n.require("type", "collision or joint_limits");
    if (n["type"].choice({"collision", "joint_limits"}) == "collision") {
      n.checkKeys({"type", "margin", "objects"});
      CollisionConstraint c;
      c.line = n.line();
      if (n.has("margin")) c.margin = n["margin"].nonNegative();
      if (n.has("objects"))
        for (const ConfigNode& o : n["objects"].items()) c.objects.push_back(o.string());
      s.collision = c;
    } else {
      n.checkKeys({"type", "margin"});
      s.jointLimits = true;
      if (n.has("margin")) s.jointLimitMargin = n["margin"].nonNegative();
    }
  }
}

void parseSolver(const ConfigNode& n, SolverOptions& o) {
  n.checkKeys({"max_iterations", "tolerance", "penalty", "max_step"});
  if (const ConfigNode iterations = n["max_iterations"]) {
    o.maxIterations = iterations.integer();
    if (o.maxIterations < 1) iterations.mustBe("at least 1");
  }
  if (n.has("tolerance")) o.constraintTolerance = n["tolerance"].positive();
  if (n.has("penalty")) o.penalty = n["penalty"].positive();
  if (n.has("max_step")) o.maxStep = n["max_step"].positive();
}

Specs parseTop(const ConfigNode& top) {
  top.checkKeys({"T", "duration", "k", "output", "objectives", "constraints", "smoothness_weight",
                 "velocity_weight", "solver"});
  top.require("T", "the number of time steps");
  top.require("duration", "in seconds");
  top.require("objectives", "a list of reach and rest objectives");
  Specs s;
  s.file = top.file();
  s.T = top["T"].integer(2, 100000);
  s.duration = top["duration"].positive();
  if (const ConfigNode k = top["k"]) {
    s.k = k.integer();
    if (s.k != 1 && s.k != 2) k.mustBe("1 or 2 (the Markov order)");
  }
  if (top.has("output")) s.output = top["output"].nonEmptyString();
  if (top.has("smoothness_weight")) s.smoothnessWeight = top["smoothness_weight"].positive();
  if (top.has("velocity_weight")) s.velocityWeight = top["velocity_weight"].nonNegative();
  parseObjectives(top["objectives"], s);
  if (top.has("constraints")) parseConstraints(top["constraints"], s);
  if (top.has("solver")) parseSolver(top["solver"], s.solver);
  return s;
}

}  // namespace

Specs parseSpecs(const std::string& yaml, const std::string& file) {
  try {
    return parseTop(ConfigNode::parse(yaml, file, "the KOMO specs file"));
  } catch (const SpecsError&) {
    throw;
  } catch (const relact::InputError& e) {
    throw SpecsError(e);
  }
}

Specs loadSpecs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SpecsError(path, 0, "", "cannot open the specs file");
  std::stringstream text;
  text << in.rdbuf();
  return parseSpecs(text.str(), path);
}

}  // namespace relact::komo
