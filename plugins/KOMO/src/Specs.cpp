// The specs reader: every key is checked, unknown keys and wrong types are errors with the
// file, the key path and the YAML line.
#include "komo/Specs.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace relact::komo {

namespace {
/// Keys and values in a message are the user's text: line breaks and controls are escaped
/// (\n, \x1b) so that the message stays one line.
std::string oneLine(const std::string& text) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if ((c < 0x20 && c != '\t') || c == 0x7f)
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else
      out += static_cast<char>(c);
  }
  return out;
}
}  // namespace

SpecsError::SpecsError(const std::string& file, int line, const std::string& key,
                       const std::string& what, int column)
    : std::runtime_error(
          oneLine(file + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                  (line > 0 && column > 0 ? ":" + std::to_string(column) : std::string()) + ": " +
                  (key.empty() ? std::string() : "key '" + key + "': ") + what)),
      key_(key),
      line_(line) {}

namespace {

/// A YAML node with its key path, so that every error can say where it is.
struct Node {
  YAML::Node node;
  std::string path;
  const std::string& file;

  int line() const { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }
  int column() const { return node.Mark().column >= 0 ? node.Mark().column + 1 : 0; }
  [[noreturn]] void fail(const std::string& what) const {
    throw SpecsError(file, line(), path, what, column());
  }
  Node child(const std::string& key) const {
    return {node[key], path.empty() ? key : path + "." + key, file};
  }
  bool has(const std::string& key) const { return node.IsMap() && node[key]; }

  void requireKeys(const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail("expected a mapping");
    for (const auto& kv : node) {
      // A list or map as a key (`{ [1, 2]: 3 }`) has no name: as<std::string> would throw.
      if (!kv.first.IsScalar()) Node{kv.first, path, file}.fail("a key must be a plain name");
      const std::string key = kv.first.Scalar();
      if (!allowed.count(key)) {
        Node bad{kv.first, path.empty() ? key : path + "." + key, file};
        bad.fail("unknown key");
      }
    }
  }
  double number() const {
    if (!node.IsScalar()) fail("expected a number");
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail("expected a finite number, got '" + node.Scalar() + "'");
    return v;
  }
  double positive() const {
    double v = number();
    if (!(v > 0)) fail("must be positive");
    return v;
  }
  double nonNegative() const {
    double v = number();
    if (!(v >= 0)) fail("must not be negative");
    return v;
  }
  int integer() const {
    double v = number();
    // Range first: converting a double outside int's range is undefined behaviour.
    if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) ||
        v != std::floor(v))
      fail("expected an integer, got '" + node.Scalar() + "'");
    return static_cast<int>(v);
  }
  std::string string() const {
    if (!node.IsScalar()) fail("expected a string");
    return node.Scalar();
  }
  std::vector<double> numbers(std::size_t size) const {
    if (!node.IsSequence() || node.size() != size)
      fail("expected a list of " + std::to_string(size) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < size; ++i)
      out.push_back(Node{node[i], path + "[" + std::to_string(i) + "]", file}.number());
    return out;
  }
  Eigen::Vector3d vector3() const {
    auto v = numbers(3);
    return {v[0], v[1], v[2]};
  }
  TimeWindow window() const {
    auto v = numbers(2);
    if (!(0 <= v[0] && v[0] <= v[1] && v[1] <= 1))
      fail("expected [begin, end] with 0 <= begin <= end <= 1 (fractions of the duration)");
    return {v[0], v[1]};
  }
  std::vector<Node> items() const {
    if (!node.IsSequence()) fail("expected a list");
    std::vector<Node> out;
    for (std::size_t i = 0; i < node.size(); ++i)
      out.push_back({node[i], path + "[" + std::to_string(i) + "]", file});
    return out;
  }
};

ReachObjective parseReach(const Node& n) {
  n.requireKeys({"type", "frame", "target", "offset", "time", "weight", "tolerance"});
  ReachObjective r;
  r.line = n.line();
  if (!n.has("frame")) n.fail("a reach objective needs 'frame'");
  if (!n.has("target")) n.fail("a reach objective needs 'target' (an object or [x, y, z])");
  r.frame = n.child("frame").string();
  Node target = n.child("target");
  if (target.node.IsSequence())
    r.targetPoint = target.vector3();
  else
    r.targetObject = target.string();
  if (n.has("offset")) r.offset = n.child("offset").vector3();
  if (n.has("time")) r.time = n.child("time").window();
  if (n.has("weight")) r.weight = n.child("weight").positive();
  if (n.has("tolerance")) r.tolerance = n.child("tolerance").positive();
  return r;
}

RestObjective parseRest(const Node& n) {
  n.requireKeys({"type", "time", "weight"});
  RestObjective r;
  if (n.has("time")) r.time = n.child("time").window();
  if (n.has("weight")) r.weight = n.child("weight").positive();
  return r;
}

void parseObjectives(const Node& list, Specs& s) {
  for (const Node& n : list.items()) {
    if (!n.has("type")) n.fail("an objective needs 'type' (reach or rest)");
    const std::string type = n.child("type").string();
    if (type == "reach")
      s.reach.push_back(parseReach(n));
    else if (type == "rest")
      s.rest.push_back(parseRest(n));
    else
      n.child("type").fail("unknown objective type '" + type + "' (reach or rest)");
  }
}

void parseConstraints(const Node& list, Specs& s) {
  for (const Node& n : list.items()) {
    if (!n.has("type")) n.fail("a constraint needs 'type' (collision or joint_limits)");
    const std::string type = n.child("type").string();
    if (type == "collision") {
      n.requireKeys({"type", "margin", "objects"});
      CollisionConstraint c;
      c.line = n.line();
      if (n.has("margin")) c.margin = n.child("margin").nonNegative();
      if (n.has("objects"))
        for (const Node& o : n.child("objects").items()) c.objects.push_back(o.string());
      s.collision = c;
    } else if (type == "joint_limits") {
      n.requireKeys({"type", "margin"});
      s.jointLimits = true;
      if (n.has("margin")) s.jointLimitMargin = n.child("margin").nonNegative();
    } else {
      n.child("type").fail("unknown constraint type '" + type + "' (collision or joint_limits)");
    }
  }
}

void parseSolver(const Node& n, SolverOptions& o) {
  n.requireKeys({"max_iterations", "tolerance", "penalty", "max_step"});
  if (n.has("max_iterations")) o.maxIterations = n.child("max_iterations").integer();
  if (n.has("tolerance")) o.constraintTolerance = n.child("tolerance").positive();
  if (n.has("penalty")) o.penalty = n.child("penalty").positive();
  if (n.has("max_step")) o.maxStep = n.child("max_step").positive();
  if (o.maxIterations < 1) n.child("max_iterations").fail("must be at least 1");
}

}  // namespace

Specs parseSpecs(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw SpecsError(file, e.mark.line + 1, "", "not valid YAML: " + e.msg, e.mark.column + 1);
  }
  Node top{root, "", file};
  top.requireKeys({"T", "duration", "k", "output", "objectives", "constraints", "smoothness_weight",
                   "velocity_weight", "solver"});
  Specs s;
  s.file = file;
  for (const char* key : {"T", "duration", "objectives"})
    if (!top.has(key)) throw SpecsError(file, top.line(), key, "missing");
  s.T = top.child("T").integer();
  if (s.T < 2 || s.T > 100000) top.child("T").fail("must be between 2 and 100000");
  s.duration = top.child("duration").positive();
  if (top.has("k")) s.k = top.child("k").integer();
  if (s.k != 1 && s.k != 2) top.child("k").fail("the Markov order must be 1 or 2");
  if (top.has("output")) s.output = top.child("output").string();
  if (s.output.empty()) top.child("output").fail("must not be empty");
  if (top.has("smoothness_weight")) s.smoothnessWeight = top.child("smoothness_weight").positive();
  if (top.has("velocity_weight")) s.velocityWeight = top.child("velocity_weight").nonNegative();
  parseObjectives(top.child("objectives"), s);
  if (s.reach.empty() && s.rest.empty()) top.child("objectives").fail("no objective given");
  if (top.has("constraints")) parseConstraints(top.child("constraints"), s);
  if (top.has("solver")) parseSolver(top.child("solver"), s.solver);
  return s;
}

Specs loadSpecs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SpecsError(path, 0, "", "cannot open the specs file");
  std::stringstream text;
  text << in.rdbuf();
  return parseSpecs(text.str(), path);
}

}  // namespace relact::komo
