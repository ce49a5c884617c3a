#pragma once
// The simulated world (SPEC §6): the URDF robot under its joint driver and the scenario's
// objects, integrated by Simbody. Simbody stays behind the pimpl: this header is Eigen-only.
#include <memory>
#include <string>
#include <vector>

#include "relact/World.h"
#include "world/WorldSpec.h"

namespace relact::internal {

class SimWorld : public relact::World {
 public:
  /// Builds the simulation. Throws InputError for a bad URDF, q0, frame or object.
  static std::unique_ptr<SimWorld> create(const WorldSpec& spec);
  ~SimWorld() override;
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Integrates to simulation time t (>= time()); the driver runs every internal step
  /// (spec.simulation.step, 1 ms by default). Called by the kernel thread.
  void advanceTo(double t);
  /// Teleports an object (scripted events, SPEC §8); a free object comes to rest there.
  /// Unknown name: std::invalid_argument.
  void moveObject(const std::string& name, const Eigen::Vector3d& pos);
  /// Sets a free object's angular velocity and the linear velocity of its centre (world frame,
  /// rad/s and m/s), e.g. to throw it. Unknown or fixed object: std::invalid_argument.
  void setObjectVelocity(const std::string& name, const Eigen::Vector3d& angular,
                         const Eigen::Vector3d& linear);
  /// Names of the free objects asleep now (resting, locked until touched; docs/world.md).
  std::vector<std::string> sleepingObjects() const;
  /// Things the kernel should log: massless links, approximated meshes, missing effort limits.
  std::vector<std::string> warnings() const;

  // relact::World -- all thread-safe, reading the snapshot taken after the last internal step.
  relact::Robot* robot() override;
  double time() const override;
  std::vector<relact::ObjectInfo> objects() const override;
  std::optional<relact::ObjectInfo> object(const std::string& name) const override;
  std::vector<relact::ContactInfo> contacts() const override;
  std::optional<relact::ObjectInfo> floor() const override;

  struct Impl;

 private:
  explicit SimWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace relact::internal
