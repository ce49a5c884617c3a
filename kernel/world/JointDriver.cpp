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

void JointDriver::cacheIndices(const SimTK::State& state) const {
  if (qIndex_.size() == robot_.coordinates.size()) return;
  qIndex_.clear();
  uIndex_.clear();
  for (std::size_t i = 0; i < robot_.coordinates.size(); ++i) {
    // Pins, sliders and planar joints have as many q as u, in the same order.
    qIndex_.push_back(robot_.coordinates[i].getFirstQIndex(state) + robot_.mobility[i]);
    uIndex_.push_back(robot_.uIndex(state, i));
  }
}

void JointDriver::driverTorque(const SimTK::State& state) const {
  const int dof = static_cast<int>(robot_.coordinates.size());
  readReference();
  cacheIndices(state);
  const SimTK::Vector& q = state.getQ();
  const SimTK::Vector& u = state.getU();
  acceleration_.resize(state.getNU());
  acceleration_ = 0;
  for (int i = 0; i < dof; ++i) {
    // A reference beyond a limit is held at the limit, as a real controller would: pushing
    // into the joint stop only heats the motors.
    const double target = std::clamp(qRef_[i], data_.lower[i], data_.upper[i]);
    const double error = target - q[qIndex_[i]];
    const double rateError = qdotRef_[i] - u[uIndex_[i]];
    acceleration_[uIndex_[i]] = data_.spec.kp * error + data_.spec.kd * rateError;
  }
  // M(q) a + g(q) in two of Simbody's O(bodies) passes instead of three (multiplyByM is two):
  // M = J^T Phi J, with J the system Jacobian and Phi the bodies' spatial inertias about their
  // origins in Ground, and g = -J^T F_gravity, so tau = J^T (Phi J a - F_gravity). Only the
  // robot's bodies move under a (the free objects hang from Ground) or feed its joints' torques.
  matter_.multiplyBySystemJacobian(state, acceleration_, bodyAcceleration_);
  bodyForce_.resize(matter_.getNumBodies());
  bodyForce_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  const SimTK::Vector_<SimTK::SpatialVec>* gravity =
      data_.spec.gravityCompensation ? &gravity_.getBodyForces(state) : nullptr;
  for (const SimTK::MobilizedBody& link : robot_.links) {
    const SimTK::MobilizedBodyIndex b = link.getMobilizedBodyIndex();
    if (b == SimTK::GroundIndex) continue;
    bodyForce_[b] = link.getBodySpatialInertiaInGround(state) * bodyAcceleration_[b];
    if (gravity) bodyForce_[b] -= (*gravity)[b];  // cancel what gravity applies
  }
  matter_.multiplyBySystemJacobianTranspose(state, bodyForce_, torque_);
  for (int i = 0; i < dof; ++i)
    data_.applied[i] = std::clamp(torque_[uIndex_[i]], -data_.effort[i], data_.effort[i]);
}

void JointDriver::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                            SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
  const int dof = static_cast<int>(robot_.coordinates.size());
  if (data_.spec.enabled) {
    driverTorque(state);
  } else {
    data_.applied.setZero();
  }
  cacheIndices(state);
  const SimTK::Vector& u = state.getU();
  for (int i = 0; i < dof; ++i) {
    const double friction = -data_.damping[i] * u[uIndex_[i]];
    mobilityForces[uIndex_[i]] += data_.applied[i] + friction;  // applyOneMobilityForce's sum
  }
}

}  // namespace relact::internal
