#include "world/UrdfRobot.h"

#include <SimTKcommon.h>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>

#include "common/InputError.h"
#include "relact/ShapeGeometry.h"
#include "world/InertiaRepair.h"

namespace relact::internal {
namespace {

namespace fs = std::filesystem;

constexpr double kTinyMass = 1e-4;          // kg, for massless moving links
constexpr double kTinyInertia = 1e-7;       // kg m^2
constexpr double kLeafSphereRadius = 0.05;  // m, a missing mesh on a link without children

/// Collects what urdfdom reports through console_bridge while it parses one file: its errors
/// are the only explanation it gives for a null model. console_bridge's handler is global, so
/// parsing is serialised.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot read URDF file");
  std::stringstream xml;
  xml << in.rdbuf();
  static std::mutex consoleMutex;
  std::lock_guard<std::mutex> lock(consoleMutex);
  CapturingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml.str());
  } catch (const std::exception& e) {
    handler.errors += std::string(handler.errors.empty() ? "" : "; ") + e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!model)
    throw InputError(path, 0, 0,
                     "invalid URDF: " +
                         (handler.errors.empty() ? "urdfdom could not parse it" : handler.errors));
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() << pose.position.x, pose.position.y, pose.position.z;
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  out.linear() = q.normalized().toRotationMatrix();
  return out;
}

relact::JointType toJointType(const urdf::Joint& joint, const std::string& file) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      return relact::JointType::Revolute;
    case urdf::Joint::CONTINUOUS:
      return relact::JointType::Continuous;
    case urdf::Joint::PRISMATIC:
      return relact::JointType::Prismatic;
    case urdf::Joint::FIXED:
      return relact::JointType::Fixed;
    case urdf::Joint::PLANAR:
      return relact::JointType::Planar;
    case urdf::Joint::FLOATING:
      return relact::JointType::Floating;
    default:
      throw InputError(file, 0, 0, "joint '" + joint.name + "' has an unknown type");
  }
}

relact::KinematicJoint toKinematicJoint(const urdf::Joint& joint, int parent, int child,
                                        RobotDescription& robot) {
  relact::KinematicJoint out;
  out.name = joint.name;
  out.type = toJointType(joint, robot.file);
  out.parentLink = parent;
  out.childLink = child;
  out.origin = toIsometry(joint.parent_to_joint_origin_transform);
  out.axis << joint.axis.x, joint.axis.y, joint.axis.z;
  const bool hasAxis =
      out.type != relact::JointType::Fixed && out.type != relact::JointType::Floating;
  if (out.type == relact::JointType::Floating && parent != 0)
    throw InputError(robot.file, 0, 0,
                     "floating joint '" + joint.name +
                         "' must attach the root link (a floating joint is the robot's free base)");
  if (hasAxis && !(out.axis.norm() > 1e-12))
    throw InputError(robot.file, 0, 0, "joint '" + joint.name + "' has a zero axis");
  if (hasAxis) out.axis.normalize();
  if (joint.limits) {
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
    out.velocity = joint.limits->velocity;
    out.effort = joint.limits->effort;
  }
  if (out.type == relact::JointType::Revolute || out.type == relact::JointType::Prismatic) {
    if (!(out.lower <= out.upper))
      throw InputError(robot.file, 0, 0,
                       "joint '" + joint.name + "': lower limit above the upper limit");
  }
  if (hasAxis && !joint.mimic && !(out.effort > 0))
    robot.warnings.push_back(robot.file + ": joint '" + joint.name +
                             "' has no effort limit; the driver does not limit its force");
  return out;
}

/// Reads the mesh's vertices (in mesh coordinates, scaled); empty when the file is unusable.
std::vector<Eigen::Vector3d> readMeshVertices(const std::string& path, const urdf::Vector3& scale) {
  std::vector<Eigen::Vector3d> vertices;
  if (!fs::is_regular_file(path)) return vertices;
  try {
    SimTK::PolygonalMesh mesh;
    mesh.loadFile(path);
    for (int i = 0; i < mesh.getNumVertices(); ++i) {
      const SimTK::Vec3& v = mesh.getVertexPosition(i);
      vertices.emplace_back(v[0] * scale.x, v[1] * scale.y, v[2] * scale.z);
    }
  } catch (const std::exception&) {
    vertices.clear();
  }
  return vertices;
}

/// Bounding capsule of a point cloud, along the longest edge of its axis-aligned box.
LinkGeometry boundingCapsule(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d center = (lo + hi) / 2;
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  double radius = 0, halfLength = 0;
  for (const Eigen::Vector3d& p : points) {
    Eigen::Vector3d d = p - center;
    halfLength = std::max(halfLength, std::abs(d[axis]));
    d[axis] = 0;
    radius = std::max(radius, d.norm());
  }
  LinkGeometry out;
  out.shape.type = relact::ShapeType::Capsule;
  out.shape.radius = std::max(radius, 1e-3);
  out.shape.length = 2 * halfLength;
  out.pose.translation() = center;
  // The capsule's axis is its local z: rotate z onto the chosen box axis.
  out.pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Unit(axis))
          .toRotationMatrix();
  return out;
}

/// A capsule from `from` to `to` (link coordinates), or a sphere when they coincide.
LinkGeometry segmentCapsule(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius) {
  LinkGeometry out;
  out.shape.type = relact::ShapeType::Capsule;
  out.shape.radius = radius;
  out.shape.length = (to - from).norm();
  out.pose.translation() = (from + to) / 2;
  if (out.shape.length > 1e-9)
    out.pose.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to - from).toRotationMatrix();
  return out;
}

/// A link whose mesh cannot be read: capsules from its origin to each child joint's origin,
/// thick in proportion to their length (arm links are roughly a third as wide as long).
std::vector<LinkGeometry> approximateLink(const urdf::Link& link, const Eigen::Vector3d& com) {
  std::vector<LinkGeometry> out;
  for (const urdf::JointSharedPtr& child : link.child_joints) {
    const Eigen::Vector3d end = toIsometry(child->parent_to_joint_origin_transform).translation();
    const double radius = std::clamp(0.3 * end.norm(), 0.04, 0.08);
    out.push_back(segmentCapsule(Eigen::Vector3d::Zero(), end, radius));
  }
  if (out.empty()) out.push_back(segmentCapsule(com / 2, com / 2, kLeafSphereRadius));
  return out;
}

std::string resolveMeshPath(const std::string& filename, const std::string& urdfFile) {
  std::string name = filename;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  if (name.rfind("package://", 0) == 0) return name;  // no ROS package path: unreadable here
  if (fs::path(name).is_absolute()) return name;
  return (fs::path(urdfFile).parent_path() / name).lexically_normal().string();
}

/// The hull of a collision mesh (link frame) and its fitted spheres.
void addMeshHull(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& vertices,
                 LinkDescription& out) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(vertices.size());
  for (const Eigen::Vector3d& v : vertices) points.push_back(pose * v);
  ConvexHull hull = convexHull(points);
  for (const FittedSphere& s : fitSpheres(hull)) {
    relact::CollisionBody body;
    body.a = body.b = s.center;
    body.radius = s.radius;
    out.meshSpheres.push_back(body);
  }
  out.hulls.push_back(std::move(hull));
}

/// The URDF's visual elements, kept for viewers; a mesh that cannot be found is warned about.
void addVisuals(const urdf::Link& link, LinkDescription& out, RobotDescription& robot) {
  for (const urdf::VisualSharedPtr& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    relact::LinkVisual v;
    v.pose = toIsometry(visual->origin);
    const urdf::Geometry& g = *visual->geometry;
    if (g.type == urdf::Geometry::MESH) {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      v.isMesh = true;
      v.meshFileAsWritten = mesh.filename;
      v.meshFile = resolveMeshPath(mesh.filename, robot.file);
      v.meshScale << mesh.scale.x, mesh.scale.y, mesh.scale.z;
      if (!fs::is_regular_file(v.meshFile)) {
        robot.warnings.push_back(robot.file + ": link '" + link.name + "': visual mesh '" +
                                 mesh.filename + "' not found; a viewer cannot draw it");
        v.meshFile.clear();
      }
    } else if (g.type == urdf::Geometry::SPHERE) {
      v.shape.type = relact::ShapeType::Sphere;
      v.shape.radius = static_cast<const urdf::Sphere&>(g).radius;
    } else if (g.type == urdf::Geometry::BOX) {
      const urdf::Vector3& dim = static_cast<const urdf::Box&>(g).dim;
      v.shape.type = relact::ShapeType::Box;
      v.shape.size << dim.x, dim.y, dim.z;
    } else if (g.type == urdf::Geometry::CYLINDER) {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
      v.shape.type = relact::ShapeType::Cylinder;
      v.shape.radius = cylinder.radius;
      v.shape.length = cylinder.length;
    }
    out.visuals.push_back(v);
  }
}

void addGeometry(const urdf::Link& link, LinkDescription& out, RobotDescription& robot) {
  bool approximated = false;
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    const Eigen::Isometry3d pose = toIsometry(collision->origin);
    const urdf::Geometry& g = *collision->geometry;
    LinkGeometry geometry;
    geometry.pose = pose;
    if (g.type == urdf::Geometry::SPHERE) {
      geometry.shape.type = relact::ShapeType::Sphere;
      geometry.shape.radius = static_cast<const urdf::Sphere&>(g).radius;
    } else if (g.type == urdf::Geometry::BOX) {
      const urdf::Vector3& dim = static_cast<const urdf::Box&>(g).dim;
      geometry.shape.type = relact::ShapeType::Box;
      geometry.shape.size << dim.x, dim.y, dim.z;
    } else if (g.type == urdf::Geometry::CYLINDER) {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
      geometry.shape.type = relact::ShapeType::Cylinder;
      geometry.shape.radius = cylinder.radius;
      geometry.shape.length = cylinder.length;
    } else if (g.type == urdf::Geometry::MESH) {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      const std::string path = resolveMeshPath(mesh.filename, robot.file);
      const std::vector<Eigen::Vector3d> vertices = readMeshVertices(path, mesh.scale);
      if (vertices.empty()) {
        robot.warnings.push_back(robot.file + ": link '" + link.name + "': mesh '" + mesh.filename +
                                 "' is missing or unreadable; approximated by capsules between "
                                 "its joint origins");
        approximated = true;
        continue;
      }
      try {
        addMeshHull(pose, vertices, out);
      } catch (const std::exception& e) {
        robot.warnings.push_back(robot.file + ": link '" + link.name + "': mesh '" + mesh.filename +
                                 "' has no volume (" + e.what() + "); bounded by a capsule");
        geometry = boundingCapsule(vertices);
        geometry.pose = pose * geometry.pose;
        out.geometry.push_back(geometry);
      }
      continue;
    }
    out.geometry.push_back(geometry);
  }
  if (approximated) {
    for (const LinkGeometry& g : approximateLink(link, out.com)) out.geometry.push_back(g);
  }
}

/// The link's inertia, repaired (with a warning) when it is slightly unphysical and the options
/// allow it; an InputError naming the link otherwise.
Eigen::Matrix3d physicalInertia(const std::string& linkName, const Eigen::Matrix3d& inertia,
                                const RobotLoadOptions& options, RobotDescription& robot) {
  const InertiaCheck check = checkInertia(inertia);
  if (check.physical) return inertia;
  const std::string what = "link '" + linkName + "' has an unphysical inertia (" + check.problem;
  if (!check.repairable)
    throw InputError(robot.file, 0, 0,
                     what + "), too far from a physical one to repair: check its <inertia>");
  if (!options.repairInertia)
    throw InputError(robot.file, 0, 0,
                     what + "); the nearest physical one has " + check.change +
                         " (world.robot.repair_inertia: true repairs it)");
  robot.warnings.push_back(robot.file + ": " + what + "); repaired to the nearest physical one, " +
                           check.change);
  return check.repaired;
}

void addInertial(const urdf::Link& link, bool moving, const RobotLoadOptions& options,
                 LinkDescription& out, RobotDescription& robot) {
  if (link.inertial && link.inertial->mass > 0) {
    const urdf::Inertial& in = *link.inertial;
    const Eigen::Isometry3d frame = toIsometry(in.origin);
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    out.mass = in.mass;
    out.com = frame.translation();
    out.inertia = physicalInertia(link.name, inertia, options, robot);
    out.inertia = frame.linear() * out.inertia * frame.linear().transpose();
    return;
  }
  if (link.inertial) out.com = toIsometry(link.inertial->origin).translation();
  if (!moving) return;  // a massless fixed link (a tool frame) is welded to its parent as it is
  robot.warnings.push_back(robot.file + ": link '" + link.name +
                           "' has no mass on a moving joint; given a tiny inertia (" +
                           std::to_string(kTinyMass) + " kg)");
  out.mass = kTinyMass;
  out.inertia = kTinyInertia * Eigen::Matrix3d::Identity();
}

/// Depth-first walk from the root, so that parents come before children and q follows the
/// chain order a user expects (joint1, joint2, ...).
void walk(const urdf::Link& link, int parentIndex, const RobotLoadOptions& options,
          RobotDescription& robot) {
  const int index = static_cast<int>(robot.links.size());
  robot.links.emplace_back();
  robot.links.back().name = link.name;
  bool moving = false;
  if (parentIndex >= 0) {
    const relact::KinematicJoint joint =
        toKinematicJoint(*link.parent_joint, parentIndex, index, robot);
    moving = joint.type != relact::JointType::Fixed;
    robot.joints.push_back(joint);
    const auto& dynamics = link.parent_joint->dynamics;
    robot.damping.push_back(dynamics && moving ? std::max(0.0, dynamics->damping) : 0.0);
  }
  LinkDescription description;
  description.name = link.name;
  addInertial(link, moving, options, description, robot);
  addGeometry(link, description, robot);
  addVisuals(link, description, robot);
  robot.links[index] = std::move(description);
  for (const urdf::LinkSharedPtr& child : link.child_links) walk(*child, index, options, robot);
}

/// URDF <mimic joint="leader" multiplier="m" offset="o"/>: the joint follows its leader.
void resolveMimics(const urdf::ModelInterface& model, RobotDescription& robot) {
  for (relact::KinematicJoint& joint : robot.joints) {
    const urdf::JointConstSharedPtr source = model.getJoint(joint.name);
    if (!source || !source->mimic) continue;
    const std::string& leader = source->mimic->joint_name;
    int index = -1;
    for (std::size_t i = 0; i < robot.joints.size(); ++i)
      if (robot.joints[i].name == leader) index = static_cast<int>(i);
    const auto single = [](relact::JointType t) {
      return t == relact::JointType::Revolute || t == relact::JointType::Continuous ||
             t == relact::JointType::Prismatic;
    };
    if (index < 0 || !single(joint.type) || !single(robot.joints[index].type) ||
        model.getJoint(leader)->mimic)
      throw InputError(robot.file, 0, 0,
                       "joint '" + joint.name + "' mimics '" + leader +
                           "', which is not a revolute, continuous or prismatic joint that "
                           "mimics none itself");
    joint.mimic = index;
    joint.multiplier = source->mimic->multiplier;
    joint.offset = source->mimic->offset;
  }
}

/// robot.floating_base: a massless "world" root and a floating joint to the URDF's root.
void makeRootFloating(RobotDescription& robot) {
  for (const relact::KinematicJoint& joint : robot.joints)
    if (joint.type == relact::JointType::Floating)
      throw InputError(robot.file, 0, 0,
                       "world.robot.floating_base: the URDF has a floating joint already ('" +
                           joint.name + "')");
  for (const LinkDescription& link : robot.links)
    if (link.name == "world")
      throw InputError(robot.file, 0, 0,
                       "world.robot.floating_base: the URDF has a link 'world' already; give it a "
                       "floating joint to the robot's body instead");
  for (relact::KinematicJoint& joint : robot.joints) {
    ++joint.parentLink;
    ++joint.childLink;
    if (joint.mimic >= 0) ++joint.mimic;  // joint indices shift with the new first joint
  }
  LinkDescription world;
  world.name = "world";
  robot.links.insert(robot.links.begin(), world);
  relact::KinematicJoint free;
  free.name = "floating_base";
  free.type = relact::JointType::Floating;
  free.parentLink = 0;
  free.childLink = 1;
  robot.joints.insert(robot.joints.begin(), free);
  robot.damping.insert(robot.damping.begin(), 0.0);
}

}  // namespace

relact::CollisionBody boundingCollisionBody(int link, const LinkGeometry& geometry) {
  const relact::BoundingCapsule capsule = relact::boundingCapsule(geometry.shape);
  relact::CollisionBody body;
  body.link = link;
  body.radius = capsule.radius;
  body.a = geometry.pose * capsule.a;
  body.b = geometry.pose * capsule.b;
  return body;
}

RobotDescription loadRobotDescription(const std::string& urdfPath,
                                      const RobotLoadOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdf(urdfPath);
  RobotDescription robot;
  robot.file = urdfPath;
  if (!model->getRoot()) throw InputError(urdfPath, 0, 0, "invalid URDF: no root link");
  if (model->getRoot()->parent_joint)  // never from urdfdom, but a root has no parent
    throw InputError(urdfPath, 0, 0, "invalid URDF: the root link has a parent joint");
  walk(*model->getRoot(), -1, options, robot);
  resolveMimics(*model, robot);
  if (options.floatingBase) makeRootFloating(robot);
  for (int l = 0; l < static_cast<int>(robot.links.size()); ++l) {
    for (const LinkGeometry& g : robot.links[l].geometry)
      robot.collision.push_back(boundingCollisionBody(l, g));
    for (relact::CollisionBody body : robot.links[l].meshSpheres) {
      body.link = l;
      robot.collision.push_back(body);
    }
  }
  return robot;
}

std::shared_ptr<const relact::KinematicModel> buildKinematicModel(
    const RobotDescription& robot, const std::vector<FrameAlias>& frames,
    const Eigen::Isometry3d& basePose) {
  std::vector<std::string> names;
  for (const LinkDescription& link : robot.links) names.push_back(link.name);
  auto model =
      std::make_shared<relact::KinematicModel>(names, robot.joints, robot.collision, basePose);
  std::vector<relact::LinkVisual> visuals;
  for (int l = 0; l < static_cast<int>(robot.links.size()); ++l)
    for (relact::LinkVisual v : robot.links[l].visuals) {
      v.link = l;
      visuals.push_back(std::move(v));
    }
  model->setVisuals(std::move(visuals));
  for (const FrameAlias& alias : frames) {
    const auto it = std::find(names.begin(), names.end(), alias.link);
    const SourceLocation& w = alias.where;
    if (it == names.end())
      throw InputError(w.file.empty() ? robot.file : w.file, w.line, w.column,
                       "frame '" + alias.name + "' is on link '" + alias.link + "', which " +
                           robot.file + " does not have");
    if (model->frameId(alias.name) >= 0)
      throw InputError(w.file.empty() ? robot.file : w.file, w.line, w.column,
                       "frame '" + alias.name + "' is already a link or frame name");
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.translation() = alias.pos;
    offset.linear() = (Eigen::AngleAxisd(alias.rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(alias.rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(alias.rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    model->addFrame(alias.name, static_cast<int>(it - names.begin()), offset);
  }
  return model;
}

std::shared_ptr<const relact::KinematicModel> loadKinematicModel(
    const std::string& urdfPath, const std::vector<FrameAlias>& frames) {
  return buildKinematicModel(loadRobotDescription(urdfPath), frames);
}

}  // namespace relact::internal
