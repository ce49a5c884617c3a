#include "world/SimbodyRobot.h"

#include "common/InputError.h"

namespace relact::internal {
namespace {

/// Joint stops must act before the integrator can step through them: they ring at
/// kStopFrequencyTimesStep / step, well below the explicit-Euler limit 2 / step.
constexpr double kStopFrequencyTimesStep = 0.5;
constexpr double kStopDissipation = 0.2;  // s/rad, Hunt-Crossley style: f = k x (1 + d xdot)

SimTK::MassProperties massProperties(const LinkDescription& link, const std::string& file) {
  const Eigen::Matrix3d& I = link.inertia;
  try {
    const SimTK::Inertia central(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                                 SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)));
    const SimTK::Vec3 com = toSimbody(link.com);
    return SimTK::MassProperties(link.mass, com,
                                 central + SimTK::Inertia::pointMassAt(com, link.mass));
  } catch (const std::exception& e) {
    throw InputError(file, 0, 0, "link '" + link.name + "' has an impossible inertia: " + e.what());
  }
}

/// Rotation whose `axis` column is the given direction: Pin turns about its z, Slider moves
/// along its x, so the mobilizer frames F (on the parent) and M (on the child) carry the joint
/// axis in that coordinate.
SimTK::Rotation alignAxis(const Eigen::Vector3d& direction, SimTK::CoordinateAxis axis) {
  return SimTK::Rotation(SimTK::UnitVec3(toSimbody(direction)), axis);
}

SimTK::MobilizedBody addLink(SimTK::MobilizedBody& parent, const relact::KinematicJoint& joint,
                             const SimTK::Body::Rigid& body) {
  const SimTK::Transform origin = toSimbody(joint.origin);
  switch (joint.type) {
    case relact::JointType::Revolute:
    case relact::JointType::Continuous: {
      const SimTK::Transform X_BM(alignAxis(joint.axis, SimTK::ZAxis), SimTK::Vec3(0));
      return SimTK::MobilizedBody::Pin(parent, origin * X_BM, body, X_BM);
    }
    case relact::JointType::Prismatic: {
      const SimTK::Transform X_BM(alignAxis(joint.axis, SimTK::XAxis), SimTK::Vec3(0));
      return SimTK::MobilizedBody::Slider(parent, origin * X_BM, body, X_BM);
    }
    case relact::JointType::Planar: {
      // Simbody's Planar turns about z and moves along x and y of its frames: the URDF normal
      // is that z, and the in-plane axes are the SDK's planarAxes, so both models agree.
      const SimTK::Transform X_BM(toSimbody(Eigen::Isometry3d(relact::planarAxes(joint.axis))));
      return SimTK::MobilizedBody::Planar(parent, origin * X_BM, body, X_BM);
    }
    case relact::JointType::Floating:
      return SimTK::MobilizedBody::Free(parent, origin, body, SimTK::Transform());
    case relact::JointType::Fixed:
      break;
  }
  return SimTK::MobilizedBody::Weld(parent, origin, body, SimTK::Transform());
}

}  // namespace

namespace {

/// q_mimic = multiplier q_leader + offset, as f(q_mimic, q_leader) = 0. The matter subsystem
/// owns the constraint and the function.
void addMimicCouplers(SimTK::SimbodyMatterSubsystem& matter, const RobotDescription& robot,
                      SimbodyRobot& out) {
  for (const relact::KinematicJoint& joint : robot.joints) {
    if (joint.mimic < 0) continue;
    const relact::KinematicJoint& leader = robot.joints[joint.mimic];
    const SimTK::MobilizedBody& body = out.links[joint.childLink];
    SimTK::Vector coefficients(3);
    coefficients[0] = 1;
    coefficients[1] = -joint.multiplier;
    coefficients[2] = -joint.offset;
    const std::vector<SimTK::MobilizedBodyIndex> bodies = {
        body.getMobilizedBodyIndex(), out.links[leader.childLink].getMobilizedBodyIndex()};
    const std::vector<SimTK::MobilizerQIndex> qs = {SimTK::MobilizerQIndex(0),
                                                    SimTK::MobilizerQIndex(0)};
    SimTK::Constraint::CoordinateCoupler(matter, new SimTK::Function::Linear(coefficients), bodies,
                                         qs);
    int leaderIndex = 0;  // the leader's q index: where its body is among the coordinates
    while (out.coordinates[leaderIndex].getMobilizedBodyIndex() !=
           out.links[leader.childLink].getMobilizedBodyIndex())
      ++leaderIndex;
    out.mimics.push_back({body, leaderIndex, joint.multiplier, joint.offset});
  }
}

}  // namespace

SimTK::Vec3 toSimbody(const Eigen::Vector3d& v) {
  return SimTK::Vec3(v.x(), v.y(), v.z());
}
Eigen::Vector3d fromSimbody(const SimTK::Vec3& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

SimTK::Transform toSimbody(const Eigen::Isometry3d& x) {
  const Eigen::Matrix3d& R = x.linear();
  // Eigen's rotation is orthonormal already: "trust me" skips Simbody's re-orthogonalisation.
  const SimTK::Rotation rotation(SimTK::Mat33(R(0, 0), R(0, 1), R(0, 2),  //
                                              R(1, 0), R(1, 1), R(1, 2),  //
                                              R(2, 0), R(2, 1), R(2, 2)),
                                 true);
  return SimTK::Transform(rotation, toSimbody(Eigen::Vector3d(x.translation())));
}

Eigen::Isometry3d fromSimbody(const SimTK::Transform& x) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const SimTK::Rotation& R = x.R();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = R[r][c];
  out.translation() = fromSimbody(x.p());
  return out;
}

SimbodyRobot addRobotToSimbody(SimTK::SimbodyMatterSubsystem& matter,
                               SimTK::GeneralForceSubsystem& forces, const RobotDescription& robot,
                               const Eigen::Isometry3d& basePose) {
  SimbodyRobot out;
  const int linkCount = static_cast<int>(robot.links.size());
  out.links.reserve(linkCount);
  out.groundFixed.assign(linkCount, false);
  const SimTK::Body::Rigid rootBody(massProperties(robot.links[0], robot.file));
  out.links.push_back(SimTK::MobilizedBody::Weld(matter.updGround(), toSimbody(basePose), rootBody,
                                                 SimTK::Transform()));
  out.groundFixed[0] = true;
  for (const relact::KinematicJoint& joint : robot.joints) {
    const SimTK::Body::Rigid body(massProperties(robot.links[joint.childLink], robot.file));
    out.links.push_back(addLink(out.links[joint.parentLink], joint, body));
    out.groundFixed[joint.childLink] =
        joint.type == relact::JointType::Fixed && out.groundFixed[joint.parentLink];
    if (joint.type == relact::JointType::Floating) {
      out.floating = out.links.back();
      out.hasFloating = true;
    }
    const bool ownCoordinate = joint.type != relact::JointType::Fixed &&
                               joint.type != relact::JointType::Floating && joint.mimic < 0;
    if (!ownCoordinate) continue;
    if (joint.type == relact::JointType::Planar) {
      for (int mobility : {1, 2, 0}) {  // relact's (x, y, yaw) are Simbody's q 1, 2, 0
        out.coordinates.push_back(out.links.back());
        out.mobility.push_back(mobility);
        out.hasStop.push_back(false);
        out.stops.emplace_back();
      }
      continue;
    }
    out.coordinates.push_back(out.links.back());
    out.mobility.push_back(0);
    const bool bounded = joint.type != relact::JointType::Continuous;
    out.hasStop.push_back(bounded);
    if (bounded) {
      // Stiffness is a placeholder until tuneStops() knows the inertia it acts on.
      out.stops.emplace_back(forces, out.links.back(), SimTK::MobilizerQIndex(0), 1.0,
                             kStopDissipation, joint.lower, joint.upper);
    } else {
      out.stops.emplace_back();
    }
  }
  addMimicCouplers(matter, robot, out);
  return out;
}

void setConfiguration(SimTK::State& state, const SimbodyRobot& robot, const Eigen::VectorXd& q) {
  for (std::size_t i = 0; i < robot.coordinates.size(); ++i)
    robot.coordinates[i].setOneQ(state, robot.mobility[i], q[static_cast<Eigen::Index>(i)]);
  for (const SimbodyRobot::Mimic& m : robot.mimics)
    m.body.setOneQ(state, 0, m.multiplier * q[m.leader] + m.offset);
}

Eigen::VectorXd configuration(const SimTK::State& state, const SimbodyRobot& robot) {
  Eigen::VectorXd q(robot.coordinates.size());
  for (std::size_t i = 0; i < robot.coordinates.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = robot.coordinates[i].getOneQ(state, robot.mobility[i]);
  return q;
}

Eigen::VectorXd velocities(const SimTK::State& state, const SimbodyRobot& robot) {
  Eigen::VectorXd u(robot.coordinates.size());
  for (std::size_t i = 0; i < robot.coordinates.size(); ++i)
    u[static_cast<Eigen::Index>(i)] = robot.coordinates[i].getOneU(state, robot.mobility[i]);
  return u;
}

Eigen::VectorXd effectiveInertias(const SimTK::SimbodyMatterSubsystem& matter,
                                  const SimTK::State& state, const SimbodyRobot& robot) {
  SimTK::Matrix MInv;
  matter.calcMInv(state, MInv);
  Eigen::VectorXd inertia(robot.coordinates.size());
  for (std::size_t i = 0; i < robot.coordinates.size(); ++i) {
    const int u = robot.uIndex(state, i);
    inertia[static_cast<Eigen::Index>(i)] = 1.0 / MInv(u, u);
  }
  return inertia;
}

void tuneStops(const SimTK::SimbodyMatterSubsystem& matter, SimTK::State& state,
               const SimbodyRobot& robot, double step) {
  const Eigen::VectorXd inertia = effectiveInertias(matter, state, robot);
  const double omega = kStopFrequencyTimesStep / step;
  for (std::size_t i = 0; i < robot.stops.size(); ++i) {
    if (!robot.hasStop[i]) continue;
    const double stiffness = inertia[static_cast<Eigen::Index>(i)] * omega * omega;
    robot.stops[i].setMaterialProperties(state, stiffness, kStopDissipation);
  }
}

}  // namespace relact::internal
