#include "world/SimWorld.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "common/InputError.h"
#include "relact/ShapeGeometry.h"
#include "world/ContactForce.h"
#include "world/FreeObjectSleep.h"
#include "world/JointDriver.h"
#include "world/SimbodyRobot.h"
#include "world/UrdfRobot.h"

namespace relact::internal {
namespace {

/// Contact springs ring at kContactFrequencyTimesStep / step for the pair's effective mass:
/// explicit integration is stable below 2 / step, and several contacts can share a body.
constexpr double kContactFrequencyTimesStep = 0.3;
constexpr double kContactDampingRatio = 0.5;
/// Viscous joint damping d on inertia I is stable for d * step / I < 2; keep it below this.
constexpr double kMaxDampingTimesStepPerInertia = 0.5;

/// The floor: a box this large and thick is a plane for anything a robot reaches.
constexpr double kFloorSize = 200.0;      // m, edge
constexpr double kFloorThickness = 10.0;  // m

relact::ObjectInfo floorObject() {
  relact::ObjectInfo floor;
  floor.name = "floor";
  floor.shape.type = relact::ShapeType::Box;
  floor.shape.size = Eigen::Vector3d(kFloorSize, kFloorSize, kFloorThickness);
  floor.pose.translation() = Eigen::Vector3d(0, 0, -kFloorThickness / 2);
  floor.fixed = true;
  return floor;
}

relact::ObjectInfo objectAt(relact::ObjectInfo info, const SimTK::Transform& pose) {
  info.pose = fromSimbody(pose);
  return info;
}

SimTK::Inertia solidInertia(const relact::Shape& s, double mass) {
  return SimTK::Inertia(toSimbody(relact::solidInertiaDiagonal(s, mass)));
}

/// Spheres along a capsule, no farther apart than their radius, so the surface between two of
/// them dips by at most 13 % of the radius.
std::vector<SimTK::Vec3> spheresAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      double radius) {
  const double length = (b - a).norm();
  const int count = 1 + static_cast<int>(std::ceil(length / std::max(radius, 1e-3)));
  std::vector<SimTK::Vec3> centers;
  for (int i = 0; i < count; ++i) {
    const double s = count == 1 ? 0.5 : static_cast<double>(i) / (count - 1);
    centers.push_back(toSimbody(Eigen::Vector3d(a + s * (b - a))));
  }
  return centers;
}

/// Contact spheres of a free object against other objects: itself for a sphere, small spheres
/// in the corners of a box and around the rims of a cylinder (what it rests on).
std::vector<std::pair<SimTK::Vec3, double>> objectSpheres(const relact::Shape& s) {
  std::vector<std::pair<SimTK::Vec3, double>> out;
  if (s.type == relact::ShapeType::Sphere) {
    out.push_back({SimTK::Vec3(0), s.radius});
  } else if (s.type == relact::ShapeType::Box) {
    const double r = s.size.minCoeff() / 10;
    const Eigen::Vector3d inner = s.size / 2 - Eigen::Vector3d::Constant(r);
    for (int corner = 0; corner < 8; ++corner)
      out.push_back(
          {SimTK::Vec3(corner & 1 ? inner.x() : -inner.x(), corner & 2 ? inner.y() : -inner.y(),
                       corner & 4 ? inner.z() : -inner.z()),
           r});
  } else {
    const double r = std::min(s.radius, s.length / 2) / 5;
    for (int end = -1; end <= 1; end += 2)
      for (int k = 0; k < 8; ++k) {
        const double angle = k * SimTK::Pi / 4;
        out.push_back({SimTK::Vec3((s.radius - r) * std::cos(angle),
                                   (s.radius - r) * std::sin(angle), end * (s.length / 2 - r)),
                       r});
      }
  }
  return out;
}

}  // namespace

/// relact::Robot, answered from SimWorld's snapshot.
class SimRobot : public relact::Robot {
 public:
  explicit SimRobot(SimWorld::Impl& world) : world_(world) {}
  int dof() const override;
  const relact::KinematicModel& model() const override;
  relact::RobotState state() const override;
  void setReference(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) override;
  std::pair<Eigen::VectorXd, Eigen::VectorXd> reference() const override;

 private:
  SimWorld::Impl& world_;
};

struct Snapshot {
  double time = 0;
  relact::RobotState robot;
  std::vector<relact::ObjectInfo> objects;
  /// Named (relact::ContactInfo) only when read: most steps' contacts nobody asks for.
  std::vector<ContactTouch> touching;
};

struct SimWorld::Impl {
  WorldSpec spec;
  RobotDescription description;
  std::shared_ptr<const relact::KinematicModel> model;
  std::vector<std::string> warnings;
  // Shared with the forces inside `system`, so declared (and destroyed) outside it.
  JointDriverData driver;
  ContactData contact;
  SimbodyRobot robot;
  std::vector<SimTK::MobilizedBody> objectBodies;  ///< per object; Ground for a fixed one
  /// per object: the massless carrier that translates a free object (see addFreeObject);
  /// the object itself for a fixed one or a single Free mobilizer
  std::vector<SimTK::MobilizedBody> objectCarriers;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::unique_ptr<SimTK::Force::Gravity> gravity;
  /// RK-Merson only. Semi-explicit Euler is stepped by hand on `state` (see semiExplicitStep).
  std::unique_ptr<SimTK::Integrator> integrator;
  SimTK::State state;
  SimTK::Vector qdot;  ///< workspace of semiExplicitStep
  FreeObjectSleep sleep;
  bool hasFreeObjects = false;
  double step = 1e-3;
  long long steps = 0;  ///< time = steps * step, without round-off drift

  std::mutex stepMutex;  ///< advanceTo / moveObject
  mutable std::mutex snapshotMutex;
  Snapshot snapshot;
  SimRobot robotView{*this};

  void build();
  void buildRobot(const RobotSpec& robotSpec);
  void buildObjects();
  void buildFloor();
  void addFreeObject(const SimTK::Body::Rigid& body);
  /// Puts free object i at `pose`, at rest.
  void setObjectPose(SimTK::State& state, std::size_t i, const SimTK::Transform& pose) const;
  void setObjectVelocity(SimTK::State& state, std::size_t i, const SimTK::Vec3& angular,
                         const SimTK::Vec3& linear) const;
  /// Index of the object `name`; std::invalid_argument naming `api` and the known objects.
  std::size_t objectIndex(const std::string& name, const char* api) const;
  /// Scenario objects come first in contact.shapes; the floor, if any, after them.
  bool shapeIsFixed(std::size_t shape) const {
    return shape >= spec.objects.size() || spec.objects[shape].info.fixed;
  }
  bool shapeCollides(std::size_t shape) const {
    return shape >= spec.objects.size() || spec.objects[shape].info.collide;
  }
  void setUpDriver(const RobotSpec& robotSpec);
  void setUpContactPairs(const SimTK::State& state);
  void warnAboutStartingPenetration();
  Eigen::VectorXd initialConfiguration(const RobotSpec& robotSpec) const;
  double pointEffectiveMass(const SimTK::State& state, const SimTK::Matrix& MInv,
                            SimTK::MobilizedBodyIndex body, const SimTK::Vec3& station) const;
  void makeIntegrator(const SimTK::State& state);
  void setUpSleep();
  bool sleepEnabled() const;
  void updateSnapshot();
  void stepOnce();
  void semiExplicitStep();
  const SimTK::State& current() const { return integrator ? integrator->getState() : state; }
  /// Replaces the simulation state (after a scripted move), discarding cached forces.
  void restart(SimTK::State next);
};

void SimWorld::Impl::buildRobot(const RobotSpec& robotSpec) {
  RobotLoadOptions options;
  options.repairInertia = robotSpec.repairInertia;
  options.floatingBase = robotSpec.floatingBase;
  description = loadRobotDescription(robotSpec.urdfPath, options);
  warnings = description.warnings;
  model = buildKinematicModel(description, robotSpec.frames, robotSpec.basePose);
  robot = addRobotToSimbody(matter, forces, description, robotSpec.basePose);
  for (const relact::CollisionBody& body : model->collisionBodies()) {
    if (robot.groundFixed[body.link]) continue;  // welded to ground: nothing to push
    for (const SimTK::Vec3& c : spheresAlong(body.a, body.b, body.radius))
      contact.spheres.push_back({robot.links[body.link].getMobilizedBodyIndex(), c, body.radius,
                                 model->linkNames()[body.link], -1});
  }
}

void SimWorld::Impl::buildObjects() {
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const ObjectSpec& object = spec.objects[i];
    const relact::ObjectInfo& info = object.info;
    ContactShape shape{info.shape,
                       SimTK::GroundIndex,
                       toSimbody(info.pose),
                       boundingRadius(info.shape),
                       info.name,
                       boundingHalfExtent(info.shape)};
    if (info.fixed) {
      objectBodies.push_back(matter.updGround());
      objectCarriers.push_back(matter.updGround());
    } else {
      const SimTK::Body::Rigid body(SimTK::MassProperties(object.mass, SimTK::Vec3(0),
                                                          solidInertia(info.shape, object.mass)));
      addFreeObject(body);
      hasFreeObjects = true;
      shape.body = objectBodies.back().getMobilizedBodyIndex();
      // A marker (collide: false) keeps its shape entry, which objects are indexed by, but
      // gets no spheres and, in setUpContactPairs, no pairs.
      if (info.collide)
        for (const auto& [center, radius] : objectSpheres(info.shape))
          contact.spheres.push_back({shape.body, center, radius, info.name, static_cast<int>(i)});
    }
    contact.shapes.push_back(shape);
  }
}

bool SimWorld::Impl::sleepEnabled() const {
  // RK-Merson keeps its own state (a lock would need it restarted); it is for accuracy checks.
  return spec.simulation.sleep && spec.simulation.integrator == IntegratorType::SemiExplicitEuler;
}

// Without sleeping, a free object moves on two mobilizers, a Translation carrying a massless
// frame and a Ball at the object's centre, rather than on one Free: the same six degrees of
// freedom and the same equations of motion (both put the rotation about the body origin, the
// translation in Ground), but Simbody inverts two 3x3 articulated inertias per object in closed
// form instead of one 6x6 through LAPACK, which was a sixth of a blocks-world step. With
// sleeping, most objects of a resting world are locked, which skips that inverse, and a locked
// Free is one body to carry through Simbody's passes instead of two: Free is then cheaper
// (bench/world/RESULTS.md, session 6).
void SimWorld::Impl::addFreeObject(const SimTK::Body::Rigid& body) {
  const FreeObjectMobilizer choice = spec.simulation.freeObjectMobilizer;
  if (choice == FreeObjectMobilizer::Free ||
      (choice == FreeObjectMobilizer::Automatic && sleepEnabled())) {
    objectBodies.push_back(SimTK::MobilizedBody::Free(matter.updGround(), body));
    objectCarriers.push_back(objectBodies.back());
    return;
  }
  objectCarriers.push_back(SimTK::MobilizedBody::Translation(
      matter.updGround(), SimTK::Transform(), SimTK::Body::Massless(), SimTK::Transform()));
  gravity->setDefaultBodyIsExcluded(objectCarriers.back(), true);  // massless: no weight anyway
  objectBodies.push_back(SimTK::MobilizedBody::Ball(objectCarriers.back(), SimTK::Transform(), body,
                                                    SimTK::Transform()));
}

void SimWorld::Impl::setObjectPose(SimTK::State& state, std::size_t i,
                                   const SimTK::Transform& pose) const {
  if (objectCarriers[i].getMobilizedBodyIndex() == objectBodies[i].getMobilizedBodyIndex()) {
    objectBodies[i].setQToFitTransform(state, pose);
  } else {
    objectCarriers[i].setQToFitTranslation(state, pose.p());
    objectBodies[i].setQToFitRotation(state, pose.R());
  }
  setObjectVelocity(state, i, SimTK::Vec3(0), SimTK::Vec3(0));
}

void SimWorld::Impl::setObjectVelocity(SimTK::State& state, std::size_t i,
                                       const SimTK::Vec3& angular,
                                       const SimTK::Vec3& linear) const {
  // Both mobilizers hang from Ground (the carrier does not rotate), so their F frames are
  // Ground's and these are world velocities of the object's origin.
  if (objectCarriers[i].getMobilizedBodyIndex() == objectBodies[i].getMobilizedBodyIndex()) {
    objectBodies[i].setUToFitVelocity(state, SimTK::SpatialVec(angular, linear));
    return;
  }
  objectCarriers[i].setUToFitLinearVelocity(state, linear);
  objectBodies[i].setUToFitAngularVelocity(state, angular);
}

void SimWorld::Impl::buildFloor() {
  const relact::ObjectInfo floor = floorObject();
  contact.shapes.push_back({floor.shape, SimTK::GroundIndex, toSimbody(floor.pose),
                            boundingRadius(floor.shape), floor.name,
                            boundingHalfExtent(floor.shape)});
}

Eigen::VectorXd SimWorld::Impl::initialConfiguration(const RobotSpec& robotSpec) const {
  const int dof = model->dof();
  const SourceLocation& w = robotSpec.q0Where;
  if (robotSpec.q0.size() == 0)
    return Eigen::VectorXd::Zero(dof).cwiseMax(model->lowerLimits()).cwiseMin(model->upperLimits());
  if (robotSpec.q0.size() != dof)
    throw InputError(w.file, w.line, w.column,
                     "q0 has " + std::to_string(robotSpec.q0.size()) + " values but " +
                         robotSpec.urdfPath + " has " + std::to_string(dof) + " joints");
  for (int i = 0; i < dof; ++i) {
    const double lo = model->lowerLimits()[i], hi = model->upperLimits()[i];
    if (robotSpec.q0[i] < lo - 1e-9 || robotSpec.q0[i] > hi + 1e-9) {
      std::ostringstream msg;
      msg << "q0[" << i << "] = " << robotSpec.q0[i] << " is outside the limits [" << lo << ", "
          << hi << "] of joint '" << model->jointNames()[i] << "'";
      throw InputError(w.file, w.line, w.column, msg.str());
    }
  }
  return robotSpec.q0;
}

void SimWorld::Impl::setUpDriver(const RobotSpec& robotSpec) {
  const int dof = model->dof();
  driver.spec = robotSpec.driver;
  driver.lower = model->lowerLimits();
  driver.upper = model->upperLimits();
  driver.effort = model->effortLimits();
  for (int i = 0; i < dof; ++i)
    if (!(driver.effort[i] > 0)) driver.effort[i] = std::numeric_limits<double>::infinity();
  driver.damping = Eigen::VectorXd::Zero(dof);
  for (const relact::KinematicJoint& joint : model->joints())
    if (joint.qIndex >= 0) driver.damping[joint.qIndex] = description.damping[joint.childLink - 1];
  driver.qdotRef = Eigen::VectorXd::Zero(dof);
  driver.applied = Eigen::VectorXd::Zero(dof);
  // The force subsystem owns the implementation; the handle may go.
  SimTK::Force::Custom(forces, new JointDriver(matter, *gravity, robot, driver));
}

double SimWorld::Impl::pointEffectiveMass(const SimTK::State& state, const SimTK::Matrix& MInv,
                                          SimTK::MobilizedBodyIndex body,
                                          const SimTK::Vec3& station) const {
  SimTK::Matrix J;
  matter.calcStationJacobian(state, body, station, J);
  Eigen::Matrix3d mobility = Eigen::Matrix3d::Zero();  // J M^-1 J^T: inverse operational mass
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < J.ncol(); ++i)
        for (int k = 0; k < J.ncol(); ++k) mobility(r, c) += J(r, i) * MInv(i, k) * J(c, k);
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mobility).eigenvalues()(2);
  return largest > 0 ? 1.0 / largest : std::numeric_limits<double>::infinity();
}

void SimWorld::Impl::setUpContactPairs(const SimTK::State& state) {
  SimTK::Matrix MInv;
  matter.calcMInv(state, MInv);
  const double omega = kContactFrequencyTimesStep / step;
  std::vector<double> sphereMass;
  for (const ContactSphere& s : contact.spheres)
    sphereMass.push_back(pointEffectiveMass(state, MInv, s.body, s.center));
  for (std::size_t s = 0; s < contact.spheres.size(); ++s) {
    const ContactSphere& sphere = contact.spheres[s];
    for (std::size_t t = 0; t < contact.shapes.size(); ++t) {
      const int target = static_cast<int>(t);
      if (sphere.object == target || !shapeCollides(t)) continue;
      const bool bothFree = sphere.object >= 0 && !shapeIsFixed(t);
      if (bothFree) {
        // Two free objects meet once: through the sphere-shaped one if there is one.
        const bool mineIsSphere = spec.objects[sphere.object].info.shape.type == ShapeType::Sphere;
        const bool otherIsSphere = spec.objects[t].info.shape.type == ShapeType::Sphere;
        if (otherIsSphere && !mineIsSphere) continue;
        if (mineIsSphere == otherIsSphere && sphere.object > target) continue;
      }
      double mass = sphereMass[s];
      if (!shapeIsFixed(t)) {
        // A point on a free rigid body moves as if it had at least a fifth of the body's mass.
        const double other = spec.objects[t].mass / 5;
        mass = std::isinf(mass) ? other : mass * other / (mass + other);
      }
      if (std::isinf(mass)) continue;
      ContactPair pair;
      pair.sphere = static_cast<int>(s);
      pair.shape = target;
      pair.stiffness = spec.contact.stiffnessScale * mass * omega * omega;
      pair.damping = 2 * kContactDampingRatio * std::sqrt(pair.stiffness * mass);
      pair.frictionDamping = 0.5 * mass / step;
      contact.pairs.push_back(pair);
    }
  }
  groupPairs(contact);
}

void SimWorld::Impl::makeIntegrator(const SimTK::State& initial) {
  if (spec.simulation.integrator == IntegratorType::SemiExplicitEuler) {
    state = initial;
    system.realize(state, SimTK::Stage::Acceleration);
    return;
  }
  auto rk = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  rk->setAccuracy(spec.simulation.accuracy);
  rk->setMaximumStepSize(step);
  integrator = std::move(rk);
  integrator->initialize(initial);
}

void SimWorld::Impl::setUpSleep() {
  contact.bodyAsleep.assign(matter.getNumBodies(), 0);
  SleepSettings settings;
  settings.enabled = sleepEnabled() && hasFreeObjects;
  sleep.setUp(settings, step, objectBodies, objectCarriers, contact, *gravity, state);
}

namespace {

/// x += h y. SimTK's `x += h * y` makes a temporary and reaches every element through a
/// virtual call: a twentieth of a blocks-world step; state vectors are contiguous.
void addScaled(SimTK::Vector& x, double h, const SimTK::Vector& y) {
  if (!x.hasContiguousData() || !y.hasContiguousData()) {
    x += h * y;
    return;
  }
  Eigen::Map<Eigen::VectorXd>(x.updContiguousScalarData(), x.size()) +=
      h * Eigen::Map<const Eigen::VectorXd>(y.getContiguousScalarData(), y.size());
}

}  // namespace

// The same update as SimTK::SemiExplicitEulerIntegrator (u += h udot(q, u); q += h N(q) u_new),
// without its per-step bookkeeping (state copies, error vectors, event and report handling),
// which costs two thirds of a 7-DOF step on this machine (docs/world.md). One force evaluation
// per step: the driver samples the state once per step, like a real 1 kHz controller.
void SimWorld::Impl::semiExplicitStep() {
  system.realize(state, SimTK::Stage::Acceleration);
  // udot first: updU() drops the state below Acceleration, and argument order is the compiler's.
  const SimTK::Vector& udot = state.getUDot();
  addScaled(state.updU(), step, udot);
  // qdot = N(q) u_new needs only the positions; realizing Velocity here would compute velocity
  // kinematics that the next step recomputes for the new q anyway.
  matter.multiplyByN(state, false, state.getU(), qdot);
  addScaled(state.updQ(), step, qdot);
  if (hasFreeObjects || robot.hasFloating) matter.normalizeQuaternions(state);
  // Mimic couplers hold at acceleration level; projecting keeps the positions from drifting.
  if (!robot.mimics.empty()) system.projectQ(state, 1e-10);
  state.updTime() = static_cast<double>(steps + 1) * step;
  system.realize(state, SimTK::Stage::Position);  // the snapshot reads body poses
}

void SimWorld::Impl::restart(SimTK::State next) {
  next.invalidateAll(SimTK::Stage::Position);
  if (integrator) {
    integrator->initialize(next);
  } else {
    state = std::move(next);
    system.realize(state, SimTK::Stage::Acceleration);
  }
}

void SimWorld::Impl::build() {
  step = spec.simulation.step;
  gravity =
      std::make_unique<SimTK::Force::Gravity>(forces, matter, SimTK::Vec3(0, 0, spec.gravity));
  if (spec.robot) buildRobot(*spec.robot);
  buildObjects();
  if (spec.floor) buildFloor();
  Eigen::VectorXd q0;
  if (spec.robot) {
    q0 = initialConfiguration(*spec.robot);
    driver.qRef = q0;
    setUpDriver(*spec.robot);
  }
  SimTK::Force::Custom(forces, new ContactForce(matter, contact));
  SimTK::State initial = system.realizeTopology();
  if (spec.robot) setConfiguration(initial, robot, q0);
  for (std::size_t i = 0; i < spec.objects.size(); ++i)
    if (!spec.objects[i].info.fixed)
      setObjectPose(initial, i, toSimbody(spec.objects[i].info.pose));
  system.realize(initial, SimTK::Stage::Position);
  if (spec.robot) {
    tuneStops(matter, initial, robot, step);
    system.realize(initial, SimTK::Stage::Position);  // new stop stiffness invalidated it
    const Eigen::VectorXd inertia = effectiveInertias(matter, initial, robot);
    for (int i = 0; i < model->dof(); ++i) {
      const double cap = kMaxDampingTimesStepPerInertia * inertia[i] / step;
      if (driver.damping[i] > cap) {
        warnings.push_back(spec.robot->urdfPath + ": damping of joint '" + model->jointNames()[i] +
                           "' reduced to " + std::to_string(cap) + " to stay stable at the step");
        driver.damping[i] = cap;
      }
    }
  }
  system.realize(initial, SimTK::Stage::Position);
  setUpContactPairs(initial);
  makeIntegrator(initial);
  setUpSleep();
  warnAboutStartingPenetration();
  updateSnapshot();
}

void SimWorld::Impl::warnAboutStartingPenetration() {
  // The contact springs are tuned for touching, not for a body that starts deep inside another:
  // that start throws the arm about (and can make the simulation diverge).
  constexpr double kTolerated = 0.01;  // m: settling on a table is less
  for (const relact::ContactInfo& c : contactInfos(contact, contact.touching)) {
    if (c.depth <= kTolerated) continue;
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.1f cm", 100 * c.depth);
    warnings.push_back("'" + c.bodyA + "' starts " + depth + " inside object '" + c.bodyB +
                       "': the contact will push it out violently (move the object or change q0)");
  }
}

void SimWorld::Impl::updateSnapshot() {
  const SimTK::State& state = current();
  Snapshot next;
  next.time = static_cast<double>(steps) * step;
  if (spec.robot) {
    next.robot.time = next.time;
    next.robot.q = configuration(state, robot);
    next.robot.qdot = velocities(state, robot);
    next.robot.tau = driver.applied;
    const SimTK::MobilizedBody& base = robot.hasFloating ? robot.floating : robot.links[0];
    next.robot.basePose = fromSimbody(base.getBodyTransform(state));
    if (robot.hasFloating) {
      // A Free mobilizer's u are the angular and linear velocity in its inboard frame F, which
      // is fixed in the world (its parent, the root, is welded to ground). The snapshot is
      // taken at Stage::Position, so the velocities are read from u, not from the cache.
      const SimTK::Rotation R_GF =
          robot.links[0].getBodyTransform(state).R() * base.getInboardFrame(state).R();
      const SimTK::Vector& u = state.getU();
      const int first = base.getFirstUIndex(state);
      const SimTK::Vec3 w(u[first], u[first + 1], u[first + 2]);
      const SimTK::Vec3 v(u[first + 3], u[first + 4], u[first + 5]);
      next.robot.baseVelocity << fromSimbody(R_GF * w), fromSimbody(R_GF * v);
    }
  }
  next.objects.reserve(spec.objects.size());
  {
    std::lock_guard<std::mutex> lock(contact.poseMutex);
    for (std::size_t i = 0; i < spec.objects.size(); ++i) {
      const SimTK::Transform pose = spec.objects[i].info.fixed
                                        ? contact.shapes[i].pose
                                        : objectBodies[i].getBodyTransform(state);
      next.objects.push_back(objectAt(spec.objects[i].info, pose));
    }
  }
  // The touches of the groups left unevaluated (asleep) are the same every step: readers get
  // them here, not the force evaluation on every step.
  next.touching = contact.touching;
  next.touching.insert(next.touching.end(), contact.staticTouches.begin(),
                       contact.staticTouches.end());
  std::lock_guard<std::mutex> lock(snapshotMutex);
  snapshot = std::move(next);
}

void SimWorld::Impl::stepOnce() {
  const double target = static_cast<double>(steps + 1) * step;
  if (integrator) {
    while (integrator->getTime() < target - 1e-12) integrator->stepTo(target);
  } else {
    semiExplicitStep();
    if (sleep.update(state)) system.realize(state, SimTK::Stage::Position);
  }
  ++steps;
}

// ---- SimRobot ----

int SimRobot::dof() const {
  return world_.model->dof();
}
const relact::KinematicModel& SimRobot::model() const {
  return *world_.model;
}

relact::RobotState SimRobot::state() const {
  std::lock_guard<std::mutex> lock(world_.snapshotMutex);
  return world_.snapshot.robot;
}

void SimRobot::setReference(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  const int n = dof();
  if (q.size() != n || (qdot.size() != 0 && qdot.size() != n))
    throw std::invalid_argument("Robot::setReference: expected q (and qdot, if given) of size " +
                                std::to_string(n) + ", got " + std::to_string(q.size()) + " and " +
                                std::to_string(qdot.size()));
  if (!q.allFinite() || !qdot.allFinite())
    throw std::invalid_argument("Robot::setReference: reference is not finite");
  std::lock_guard<std::mutex> lock(world_.driver.mutex);
  world_.driver.qRef = q;
  if (qdot.size() == 0) {
    world_.driver.qdotRef.setZero();
  } else {
    world_.driver.qdotRef = qdot;
  }
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> SimRobot::reference() const {
  std::lock_guard<std::mutex> lock(world_.driver.mutex);
  return {world_.driver.qRef, world_.driver.qdotRef};
}

// ---- SimWorld ----

SimWorld::SimWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimWorld::~SimWorld() = default;

std::unique_ptr<SimWorld> SimWorld::create(const WorldSpec& spec) {
  auto impl = std::make_unique<Impl>();
  impl->spec = spec;
  try {
    impl->build();
  } catch (const SimTK::Exception::Base& e) {
    // Simbody checks what the readers let through (e.g. an inertia that is not finite); its
    // message spans lines: one line here, naming the scenario.
    std::istringstream lines(e.getMessageText());
    std::string message, word;
    while (lines >> word) message += (message.empty() ? "" : " ") + word;
    throw InputError(spec.scenarioFile, 0, 0, "Simbody cannot build this world: " + message);
  }
  return std::unique_ptr<SimWorld>(new SimWorld(std::move(impl)));
}

void SimWorld::advanceTo(double t) {
  std::lock_guard<std::mutex> lock(impl_->stepMutex);
  bool stepped = false;
  while (static_cast<double>(impl_->steps + 1) * impl_->step <= t + 1e-9 * impl_->step) {
    impl_->stepOnce();
    stepped = true;
  }
  // Readers see the world at the times the kernel advances to; a snapshot per internal step
  // (copies of every pose, name and contact) cost a fifth of a cluttered world's step.
  if (stepped) impl_->updateSnapshot();
}

std::size_t SimWorld::Impl::objectIndex(const std::string& name, const char* api) const {
  const std::vector<ObjectSpec>& objects = spec.objects;
  std::size_t i = 0;
  while (i < objects.size() && objects[i].info.name != name) ++i;
  if (i == objects.size()) {
    std::string known;
    for (const ObjectSpec& o : objects) known += (known.empty() ? "" : ", ") + o.info.name;
    throw std::invalid_argument(std::string(api) + ": no object named '" + name +
                                "' in the world (objects: " + (known.empty() ? "none" : known) +
                                ")");
  }
  return i;
}

void SimWorld::setObjectVelocity(const std::string& name, const Eigen::Vector3d& angular,
                                 const Eigen::Vector3d& linear) {
  std::lock_guard<std::mutex> lock(impl_->stepMutex);
  const std::size_t i = impl_->objectIndex(name, "SimWorld::setObjectVelocity");
  if (impl_->spec.objects[i].info.fixed)
    throw std::invalid_argument("SimWorld::setObjectVelocity: object '" + name +
                                "' is fixed and cannot move");
  SimTK::State state = impl_->current();
  impl_->sleep.wake(state, i);
  impl_->setObjectVelocity(state, i, toSimbody(angular), toSimbody(linear));
  impl_->restart(std::move(state));
  impl_->updateSnapshot();
}

void SimWorld::moveObject(const std::string& name, const Eigen::Vector3d& pos) {
  std::lock_guard<std::mutex> lock(impl_->stepMutex);
  const std::vector<ObjectSpec>& objects = impl_->spec.objects;
  const std::size_t i = impl_->objectIndex(name, "SimWorld::moveObject");
  SimTK::State state = impl_->current();
  if (objects[i].info.fixed) {
    // What rested on it, or now lies in its way, has to feel it again.
    impl_->sleep.wakeAll(state);
    std::lock_guard<std::mutex> poseLock(impl_->contact.poseMutex);
    impl_->contact.shapes[i].pose.updP() = toSimbody(pos);
  } else {
    impl_->sleep.wake(state, i);  // and what rests on it: it falls when its support goes
    // Read from the live state: a copied State's cache is not trusted by Simbody.
    SimTK::Transform pose = impl_->objectBodies[i].getBodyTransform(impl_->current());
    pose.updP() = toSimbody(pos);
    impl_->setObjectPose(state, i, pose);
  }
  // Forces were computed for the old pose; the integration starts over from the new one.
  impl_->restart(std::move(state));
  impl_->updateSnapshot();
}

std::optional<relact::ObjectInfo> SimWorld::floor() const {
  if (!impl_->spec.floor) return std::nullopt;
  return floorObject();
}

std::vector<std::string> SimWorld::sleepingObjects() const {
  std::lock_guard<std::mutex> lock(impl_->stepMutex);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < impl_->spec.objects.size(); ++i)
    if (impl_->sleep.asleep(i)) names.push_back(impl_->spec.objects[i].info.name);
  return names;
}

std::vector<std::string> SimWorld::warnings() const {
  return impl_->warnings;
}

relact::Robot* SimWorld::robot() {
  return impl_->spec.robot ? &impl_->robotView : nullptr;
}

double SimWorld::time() const {
  std::lock_guard<std::mutex> lock(impl_->snapshotMutex);
  return impl_->snapshot.time;
}

std::vector<relact::ObjectInfo> SimWorld::objects() const {
  std::lock_guard<std::mutex> lock(impl_->snapshotMutex);
  return impl_->snapshot.objects;
}

std::optional<relact::ObjectInfo> SimWorld::object(const std::string& name) const {
  std::lock_guard<std::mutex> lock(impl_->snapshotMutex);
  for (const relact::ObjectInfo& o : impl_->snapshot.objects)
    if (o.name == name) return o;
  return std::nullopt;
}

std::vector<relact::ContactInfo> SimWorld::contacts() const {
  std::vector<ContactTouch> touching;
  {
    std::lock_guard<std::mutex> lock(impl_->snapshotMutex);
    touching = impl_->snapshot.touching;
  }
  // Pairs, spheres and names do not change after create().
  return contactInfos(impl_->contact, touching);
}

}  // namespace relact::internal
