#include "world/WorldSpec.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <set>

#include "common/InputError.h"

namespace relact::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDefaultDensity = 1000.0;  // kg/m^3, water: a plausible default for props
// Beyond 10 km an object's inertia (mass times size squared) overflows to inf and Simbody
// refuses the model; no scene a robot works in is that large.
constexpr double kMaxExtent = 1e4;  // m
const char* const kMaxExtentText = "must be at most 10000 m";

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    const YAML::Mark mark = node.Mark();
    throw InputError(file_, mark.line >= 0 ? mark.line + 1 : 0,
                     mark.column >= 0 ? mark.column + 1 : 0, message);
  }

  SourceLocation where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    return {file_, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
  }

  void requireMap(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping");
  }

  /// Every key of `node` must be in `allowed`: a typo must not silently fall back to a default.
  void checkKeys(const YAML::Node& node, const std::string& what,
                 const std::set<std::string>& allowed) const {
    for (const auto& entry : node) {
      // A list or map as a key (`{ [1, 2]: 3 }`) has no name: as<std::string> would throw.
      if (!entry.first.IsScalar()) fail(entry.first, "a key in " + what + " must be a plain name");
      const std::string key = entry.first.Scalar();
      if (allowed.count(key)) continue;
      std::string list;
      for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
      fail(entry.first,
           "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
    }
  }

  double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, what + " must be a number, not '" + node.Scalar() + "'");
    }
    // .nan and .inf are YAML numbers; in a pose, size or gain they only poison the simulation.
    if (!std::isfinite(value))
      fail(node, what + " must be a finite number, not '" + node.Scalar() + "'");
    return value;
  }

  double positive(const YAML::Node& node, const std::string& what) const {
    const double value = number(node, what);
    if (!(value > 0) || !std::isfinite(value))
      fail(node, what + " must be positive, not " + node.Scalar());
    return value;
  }

  bool boolean(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(node, what + " must be true or false, not '" + node.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, what + " must be a non-empty string");
    return node.Scalar();
  }

  Eigen::VectorXd vector(const YAML::Node& node, const std::string& what, int size = -1) const {
    if (!node.IsSequence()) fail(node, what + " must be a list of numbers");
    if (size >= 0 && static_cast<int>(node.size()) != size)
      fail(node, what + " must have " + std::to_string(size) + " numbers, not " +
                     std::to_string(node.size()));
    Eigen::VectorXd out(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) out[i] = number(node[i], what);
    return out;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& what) const {
    return vector(node, what, 3);
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  // URDF convention: fixed axes x, y, z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d parsePose(const Parser& p, const YAML::Node& node, const std::string& what) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (node["pos"]) pose.translation() = p.vector3(node["pos"], what + ".pos");
  if (node["rpy"]) pose.linear() = rotationFromRpy(p.vector3(node["rpy"], what + ".rpy"));
  return pose;
}

std::string resolvePath(const std::string& path, const std::string& scenarioFile) {
  namespace fs = std::filesystem;
  if (fs::path(path).is_absolute()) return path;
  return (fs::path(scenarioFile).parent_path() / path).lexically_normal().string();
}

FrameAlias parseFrame(const Parser& p, const std::string& name, const YAML::Node& node) {
  const std::string what = "frame '" + name + "'";
  p.requireMap(node, what);
  p.checkKeys(node, what, {"link", "pos", "rpy"});
  FrameAlias frame;
  frame.name = name;
  frame.where = p.where(node);
  if (!node["link"]) p.fail(node, what + " needs a 'link'");
  frame.link = p.text(node["link"], what + ".link");
  if (node["pos"]) frame.pos = p.vector3(node["pos"], what + ".pos");
  if (node["rpy"]) frame.rpy = p.vector3(node["rpy"], what + ".rpy");
  return frame;
}

DriverSpec parseDriver(const Parser& p, const YAML::Node& node) {
  p.requireMap(node, "robot.driver");
  p.checkKeys(node, "robot.driver", {"enabled", "kp", "kd", "gravity_compensation"});
  DriverSpec driver;
  if (node["enabled"]) driver.enabled = p.boolean(node["enabled"], "driver.enabled");
  if (node["kp"]) driver.kp = p.number(node["kp"], "driver.kp");
  if (node["kd"]) driver.kd = p.number(node["kd"], "driver.kd");
  if (driver.kp < 0) p.fail(node["kp"], "driver.kp must not be negative");
  if (driver.kd < 0) p.fail(node["kd"], "driver.kd must not be negative");
  if (node["gravity_compensation"])
    driver.gravityCompensation = p.boolean(node["gravity_compensation"], "gravity_compensation");
  return driver;
}

RobotSpec parseRobot(const Parser& p, const YAML::Node& node) {
  p.requireMap(node, "world.robot");
  p.checkKeys(node, "world.robot", {"urdf", "q0", "base", "frames", "driver", "repair_inertia", "floating_base"});
  RobotSpec robot;
  robot.where = p.where(node);
  robot.q0Where = robot.where;
  if (!node["urdf"]) p.fail(node, "world.robot needs a 'urdf' file");
  robot.urdfPath = resolvePath(p.text(node["urdf"], "robot.urdf"), p.file());
  if (node["q0"]) {
    robot.q0 = p.vector(node["q0"], "robot.q0");
    robot.q0Where = p.where(node["q0"]);
  }
  if (const YAML::Node base = node["base"]) {
    p.requireMap(base, "robot.base");
    p.checkKeys(base, "robot.base", {"pos", "rpy"});
    robot.basePose = parsePose(p, base, "robot.base");
  }
  if (const YAML::Node frames = node["frames"]) {
    p.requireMap(frames, "robot.frames");
    for (const auto& entry : frames)
      robot.frames.push_back(parseFrame(p, p.text(entry.first, "frame name"), entry.second));
  }
  if (node["driver"]) robot.driver = parseDriver(p, node["driver"]);
  if (node["repair_inertia"])
    robot.repairInertia = p.boolean(node["repair_inertia"], "robot.repair_inertia");
  if (node["floating_base"])
    robot.floatingBase = p.boolean(node["floating_base"], "robot.floating_base");
  return robot;
}

relact::Shape parseShape(const Parser& p, const YAML::Node& node, const std::string& what) {
  if (!node["shape"]) p.fail(node, what + " needs a 'shape' (box, sphere or cylinder)");
  const std::string type = p.text(node["shape"], what + ".shape");
  relact::Shape shape;
  if (type == "box") {
    p.checkKeys(node, what + " (box)",
                {"name", "shape", "size", "pos", "rpy", "fixed", "mass", "collide"});
    if (!node["size"]) p.fail(node, what + ": a box needs 'size: [x, y, z]'");
    shape.type = ShapeType::Box;
    shape.size = p.vector3(node["size"], what + ".size");
    for (int i = 0; i < 3; ++i) {
      if (!(shape.size[i] > 0)) p.fail(node["size"][i], what + ".size must be positive");
      if (shape.size[i] > kMaxExtent) p.fail(node["size"][i], what + ".size " + kMaxExtentText);
    }
  } else if (type == "sphere") {
    p.checkKeys(node, what + " (sphere)",
                {"name", "shape", "radius", "pos", "rpy", "fixed", "mass", "collide"});
    if (!node["radius"]) p.fail(node, what + ": a sphere needs a 'radius'");
    shape.type = ShapeType::Sphere;
    shape.radius = p.positive(node["radius"], what + ".radius");
    if (shape.radius > kMaxExtent) p.fail(node["radius"], what + ".radius " + kMaxExtentText);
  } else if (type == "cylinder") {
    p.checkKeys(node, what + " (cylinder)",
                {"name", "shape", "radius", "length", "pos", "rpy", "fixed", "mass", "collide"});
    if (!node["radius"] || !node["length"])
      p.fail(node, what + ": a cylinder needs 'radius' and 'length' (along its z axis)");
    shape.type = ShapeType::Cylinder;
    shape.radius = p.positive(node["radius"], what + ".radius");
    shape.length = p.positive(node["length"], what + ".length");
    if (shape.radius > kMaxExtent) p.fail(node["radius"], what + ".radius " + kMaxExtentText);
    if (shape.length > kMaxExtent) p.fail(node["length"], what + ".length " + kMaxExtentText);
  } else {
    p.fail(node["shape"],
           what + ": unknown shape '" + type + "' (expected box, sphere or cylinder)");
  }
  return shape;
}

ObjectSpec parseObject(const Parser& p, const YAML::Node& node, std::size_t index) {
  std::string what = "world.objects[" + std::to_string(index) + "]";
  p.requireMap(node, what);
  if (!node["name"]) p.fail(node, what + " needs a 'name'");
  ObjectSpec object;
  object.where = p.where(node);
  object.info.name = p.text(node["name"], what + ".name");
  what = "object '" + object.info.name + "'";
  object.info.shape = parseShape(p, node, what);
  object.info.pose = parsePose(p, node, what);
  object.info.fixed = node["fixed"] ? p.boolean(node["fixed"], what + ".fixed") : false;
  object.info.collide = node["collide"] ? p.boolean(node["collide"], what + ".collide") : true;
  object.mass = node["mass"] ? p.positive(node["mass"], what + ".mass")
                             : kDefaultDensity * shapeVolume(object.info.shape);
  return object;
}

SimulationSpec parseSimulation(const Parser& p, const YAML::Node& node) {
  p.requireMap(node, "world.simulation");
  p.checkKeys(node, "world.simulation", {"integrator", "step", "accuracy"});
  SimulationSpec sim;
  if (const YAML::Node integrator = node["integrator"]) {
    const std::string name = p.text(integrator, "simulation.integrator");
    if (name == "semi_explicit_euler") {
      sim.integrator = IntegratorType::SemiExplicitEuler;
    } else if (name == "rk_merson") {
      sim.integrator = IntegratorType::RungeKuttaMerson;
    } else {
      p.fail(integrator,
             "unknown integrator '" + name + "' (expected semi_explicit_euler or rk_merson)");
    }
  }
  if (node["step"]) {
    sim.step = p.positive(node["step"], "simulation.step");
    // The driver must run at >= 1 kHz (SPEC §6); the step is its period.
    if (sim.step > 1e-3) p.fail(node["step"], "simulation.step must be at most 0.001 s (1 kHz)");
  }
  if (node["accuracy"]) sim.accuracy = p.positive(node["accuracy"], "simulation.accuracy");
  return sim;
}

ContactSpec parseContact(const Parser& p, const YAML::Node& node) {
  p.requireMap(node, "world.contact");
  p.checkKeys(node, "world.contact", {"friction", "stiffness_scale"});
  ContactSpec contact;
  if (node["friction"]) {
    contact.friction = p.number(node["friction"], "contact.friction");
    if (contact.friction < 0) p.fail(node["friction"], "contact.friction must not be negative");
  }
  if (node["stiffness_scale"])
    contact.stiffnessScale = p.positive(node["stiffness_scale"], "contact.stiffness_scale");
  return contact;
}

}  // namespace

double shapeVolume(const relact::Shape& shape) {
  switch (shape.type) {
    case ShapeType::Box:
      return shape.size.prod();
    case ShapeType::Sphere:
      return 4.0 / 3.0 * kPi * std::pow(shape.radius, 3);
    case ShapeType::Cylinder:
      return kPi * shape.radius * shape.radius * shape.length;
    case ShapeType::Capsule:
      return kPi * shape.radius * shape.radius * (shape.length + 4.0 / 3.0 * shape.radius);
  }
  return 0.0;
}

WorldSpec parseWorldSpec(const YAML::Node& world, const std::string& scenarioFile) {
  const Parser p(scenarioFile);
  WorldSpec spec;
  spec.scenarioFile = scenarioFile;
  if (!world || world.IsNull()) return spec;
  p.requireMap(world, "world");
  p.checkKeys(world, "world", {"robot", "objects", "gravity", "floor", "simulation", "contact"});
  if (world["robot"]) spec.robot = parseRobot(p, world["robot"]);
  if (const YAML::Node objects = world["objects"]) {
    if (!objects.IsSequence()) p.fail(objects, "world.objects must be a list");
    std::set<std::string> names;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      spec.objects.push_back(parseObject(p, objects[i], i));
      if (!names.insert(spec.objects.back().info.name).second)
        p.fail(objects[i], "duplicate object name '" + spec.objects.back().info.name + "'");
    }
  }
  if (world["gravity"]) spec.gravity = p.number(world["gravity"], "world.gravity");
  if (world["floor"]) spec.floor = p.boolean(world["floor"], "world.floor");
  if (world["simulation"]) spec.simulation = parseSimulation(p, world["simulation"]);
  if (world["contact"]) spec.contact = parseContact(p, world["contact"]);
  return spec;
}

}  // namespace relact::internal
