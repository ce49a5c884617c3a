#pragma once
// Geometry shared by the world, the kinematic collision model and planners.
#include <Eigen/Geometry>
#include <string>

namespace relact {

enum class ShapeType { Box, Sphere, Cylinder, Capsule };

/// A primitive shape centred at its frame's origin. Box: full edge lengths `size`.
/// Cylinder and capsule: axis along local z, `length` is the length of the axis segment.
struct Shape {
  ShapeType type = ShapeType::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double length = 0.0;
};

/// A world object as the scenario declares it and the simulation moves it.
struct ObjectInfo {
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool fixed = true;
  /// false: a marker (scenario key `collide: false`): the simulation gives it no contact and
  /// reports none, and planners should not keep clear of it.
  bool collide = true;
};

}  // namespace relact
