#include "world/WorldSpec.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <set>

namespace relact::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDefaultDensity = 1000.0;  // kg/m^3, water: a plausible default for props
// Beyond 10 km an object's inertia (mass times size squared) overflows to inf and Simbody
// refuses the model; no scene a robot works in is that large.
constexpr double kMaxExtent = 1e4;  // m
const char* const kMaxExtentText = "at most 10000 m";

SourceLocation where(const ConfigNode& node) {
  return {node.file(), node.line(), node.column()};
}

Eigen::Vector3d vector3(const ConfigNode& node) {
  const std::vector<double> v = node.numbers(3);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  // URDF convention: fixed axes x, y, z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d parsePose(const ConfigNode& node) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (node.has("pos")) pose.translation() = vector3(node["pos"]);
  if (node.has("rpy")) pose.linear() = rotationFromRpy(vector3(node["rpy"]));
  return pose;
}

std::string resolvePath(const std::string& path, const std::string& scenarioFile) {
  namespace fs = std::filesystem;
  if (fs::path(path).is_absolute()) return path;
  return (fs::path(scenarioFile).parent_path() / path).lexically_normal().string();
}

FrameAlias parseFrame(const std::string& name, const ConfigNode& node) {
  node.checkKeys({"link", "pos", "rpy"});
  node.require("link", "the robot link the frame is attached to");
  FrameAlias frame;
  frame.name = name;
  frame.where = where(node);
  frame.link = node["link"].nonEmptyString();
  if (node.has("pos")) frame.pos = vector3(node["pos"]);
  if (node.has("rpy")) frame.rpy = vector3(node["rpy"]);
  return frame;
}

DriverSpec parseDriver(const ConfigNode& node) {
  node.checkKeys({"enabled", "kp", "kd", "gravity_compensation"});
  DriverSpec driver;
  if (node.has("enabled")) driver.enabled = node["enabled"].boolean();
  if (node.has("kp")) driver.kp = node["kp"].nonNegative();
  if (node.has("kd")) driver.kd = node["kd"].nonNegative();
  if (node.has("gravity_compensation"))
    driver.gravityCompensation = node["gravity_compensation"].boolean();
  return driver;
}

RobotSpec parseRobot(const ConfigNode& node) {
  node.checkKeys({"urdf", "q0", "base", "frames", "driver", "repair_inertia", "floating_base"});
  RobotSpec robot;
  robot.where = where(node);
  robot.q0Where = robot.where;
  node.require("urdf", "the robot's URDF file");
  robot.urdfPath = resolvePath(node["urdf"].nonEmptyString(), node.file());
  if (node.has("q0")) {
    const std::vector<double> q0 = node["q0"].numbers();
    robot.q0 = Eigen::Map<const Eigen::VectorXd>(q0.data(), static_cast<Eigen::Index>(q0.size()));
    robot.q0Where = where(node["q0"]);
  }
  if (const ConfigNode base = node["base"]) {
    base.checkKeys({"pos", "rpy"});
    robot.basePose = parsePose(base);
  }
  if (const ConfigNode frames = node["frames"])
    for (const auto& [name, frame] : frames.entries())
      robot.frames.push_back(parseFrame(name, frame));
  if (node.has("driver")) robot.driver = parseDriver(node["driver"]);
  if (node.has("repair_inertia")) robot.repairInertia = node["repair_inertia"].boolean();
  if (node.has("floating_base")) robot.floatingBase = node["floating_base"].boolean();
  return robot;
}

/// A length of a shape: positive and at most kMaxExtent.
double extent(const ConfigNode& node) {
  const double value = node.positive();
  if (value > kMaxExtent) node.mustBe(kMaxExtentText);
  return value;
}

relact::Shape parseShape(const ConfigNode& node) {
  node.require("shape", "box, sphere or cylinder");
  const std::string type = node["shape"].choice({"box", "sphere", "cylinder"});
  relact::Shape shape;
  if (type == "box") {
    node.checkKeys({"name", "shape", "size", "pos", "rpy", "fixed", "mass", "collide"});
    node.require("size", "[x, y, z] in m");
    shape.type = ShapeType::Box;
    node["size"].numbers(3);  // the list's own mistakes first, then each length's
    for (int i = 0; i < 3; ++i) shape.size[i] = extent(node["size"][static_cast<std::size_t>(i)]);
  } else if (type == "sphere") {
    node.checkKeys({"name", "shape", "radius", "pos", "rpy", "fixed", "mass", "collide"});
    node.require("radius", "in m");
    shape.type = ShapeType::Sphere;
    shape.radius = extent(node["radius"]);
  } else {
    node.checkKeys({"name", "shape", "radius", "length", "pos", "rpy", "fixed", "mass", "collide"});
    node.require("radius", "in m");
    node.require("length", "in m, along the cylinder's z axis");
    shape.type = ShapeType::Cylinder;
    shape.radius = extent(node["radius"]);
    shape.length = extent(node["length"]);
  }
  return shape;
}

ObjectSpec parseObject(ConfigNode node) {
  node.expectMap();
  node.require("name", "what facts and activities call the object");
  ObjectSpec object;
  object.where = where(node);
  object.info.name = node["name"].nonEmptyString();
  // Messages name the object by its name: nobody counts list items.
  const std::string list = node.path().substr(0, node.path().rfind('['));
  node = node.renamed(list + "['" + object.info.name + "']");
  object.info.shape = parseShape(node);
  object.info.pose = parsePose(node);
  object.info.fixed = node.has("fixed") ? node["fixed"].boolean() : false;
  object.info.collide = node.has("collide") ? node["collide"].boolean() : true;
  object.mass =
      node.has("mass") ? node["mass"].positive() : kDefaultDensity * shapeVolume(object.info.shape);
  return object;
}

SimulationSpec parseSimulation(const ConfigNode& node) {
  node.checkKeys({"integrator", "step", "accuracy", "sleep"});
  SimulationSpec sim;
  if (node.has("integrator"))
    sim.integrator = node["integrator"].choice({"semi_explicit_euler", "rk_merson"}) == "rk_merson"
                         ? IntegratorType::RungeKuttaMerson
                         : IntegratorType::SemiExplicitEuler;
  if (const ConfigNode step = node["step"]) {
    sim.step = step.positive();
    // The driver runs at >= 1 kHz (docs/world.md); the step is its period.
    if (sim.step > 1e-3) step.mustBe("at most 0.001 s (the driver runs at 1 kHz or faster)");
  }
  if (node.has("accuracy")) sim.accuracy = node["accuracy"].positive();
  if (node.has("sleep")) sim.sleep = node["sleep"].boolean();
  return sim;
}

ContactSpec parseContact(const ConfigNode& node) {
  node.checkKeys({"friction", "stiffness_scale"});
  ContactSpec contact;
  if (node.has("friction")) contact.friction = node["friction"].nonNegative();
  if (node.has("stiffness_scale")) contact.stiffnessScale = node["stiffness_scale"].positive();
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

WorldSpec parseWorldSpec(const ConfigNode& world) {
  WorldSpec spec;
  spec.scenarioFile = world.file();
  if (!world || world.isNull()) return spec;
  world.checkKeys({"robot", "objects", "gravity", "floor", "simulation", "contact"});
  if (world.has("robot")) spec.robot = parseRobot(world["robot"]);
  if (const ConfigNode objects = world["objects"]) {
    std::set<std::string> names;
    for (const ConfigNode& item : objects.items()) {
      spec.objects.push_back(parseObject(item));
      if (!names.insert(spec.objects.back().info.name).second)
        item.fail(objects.name() + " has a duplicate object name '" +
                  spec.objects.back().info.name + "'");
    }
  }
  if (world.has("gravity")) spec.gravity = world["gravity"].number();
  if (world.has("floor")) spec.floor = world["floor"].boolean();
  if (world.has("simulation")) spec.simulation = parseSimulation(world["simulation"]);
  if (world.has("contact")) spec.contact = parseContact(world["contact"]);
  return spec;
}

WorldSpec parseWorldSpec(const YAML::Node& world, const std::string& scenarioFile) {
  return parseWorldSpec(ConfigNode::fromYaml(world, scenarioFile, "world"));
}

}  // namespace relact::internal
