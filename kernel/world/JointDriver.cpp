#include "world/JointDriver.h"

namespace relact::internal {

JointDriver::JointDriver(const SimTK::SimbodyMatterSubsystem& matter,
                         const SimTK::Force::Gravity& gravity, const SimbodyRobot& robot,
                         const JointDriverData& data)
    : matter_(matter), gravity_(gravity), robot_(robot), data_(data) {}

void JointDriver::readReference() const {
  std::lock_guard<std::mutex> lock(data_.mutex);
  qRef_ = data_.qRef;
  qdotRef_ = data_.qdotRef;
}

void JointDriver::driverTorque(const SimTK::State& state) const {
  const int dof = static_cast<int>(robot_.coordinates.size());
  readReference();
  acceleration_.resize(state.getNU());
  acceleration_ = 0;
  for (int i = 0; i < dof; ++i) {
    const SimTK::MobilizedBody& body = robot_.coordinates[i];
    // A reference beyond a limit is held at the limit, as a real controller would: pushing
    // into the joint stop only heats the motors.
    const double target = std::clamp(qRef_[i], data_.lower[i], data_.upper[i]);
    const int mobility = robot_.mobility[i];
    const double error = target - body.getOneQ(state, mobility);
    const double rateError = qdotRef_[i] - body.getOneU(state, mobility);
    acceleration_[robot_.uIndex(state, i)] = data_.spec.kp * error + data_.spec.kd * rateError;
  }
  matter_.multiplyByM(state, acceleration_, inertial_);
  if (data_.spec.gravityCompensation) {
    matter_.multiplyBySystemJacobianTranspose(state, gravity_.getBodyForces(state), gravityForce_);
  }
  for (int i = 0; i < dof; ++i) {
    const int u = robot_.uIndex(state, i);
    double tau = inertial_[u];
    if (data_.spec.gravityCompensation) tau -= gravityForce_[u];  // cancel what gravity applies
    data_.applied[i] = std::clamp(tau, -data_.effort[i], data_.effort[i]);
  }
}

void JointDriver::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                            SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
  const int dof = static_cast<int>(robot_.coordinates.size());
  if (data_.spec.enabled) {
    driverTorque(state);
  } else {
    data_.applied.setZero();
  }
  for (int i = 0; i < dof; ++i) {
    const SimTK::MobilizedBody& body = robot_.coordinates[i];
    const int mobility = robot_.mobility[i];
    const double friction = -data_.damping[i] * body.getOneU(state, mobility);
    body.applyOneMobilityForce(state, mobility, data_.applied[i] + friction, mobilityForces);
  }
}

}  // namespace relact::internal
