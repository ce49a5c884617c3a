#pragma once
// The one place that knows the geometry of the primitive shapes (relact::Shape): the world's
// contact force, the planners' distances (KinematicModel::distance), the sensors and the URDF
// loader all ask these functions, so they cannot disagree about where a surface is.
// Every shape is centred at its frame's origin (Shapes.h); functions named *Local take points
// and directions in that frame.
#include <Eigen/Geometry>
#include <optional>

#include "relact/Shapes.h"

namespace relact {

/// Signed distance to a shape's surface (negative inside) and the outward unit normal there:
/// the gradient of the distance with respect to the point.
struct ShapeDistance {
  double distance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Signed distance of point p (shape frame); the normal is in the shape frame.
ShapeDistance shapeDistanceLocal(const Shape& shape, const Eigen::Vector3d& p);

/// Signed distance of world point p to `shape` placed at world `pose`; the normal in world.
ShapeDistance shapeDistance(const Shape& shape, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& p);

/// Signed distance of point p to the capsule of `radius` about the segment a–b (a ball when
/// a == b), all in one frame: how the robot's collision bodies are measured.
double capsuleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       double radius);

/// Radius of the smallest sphere about the shape's origin that contains the shape.
double boundingRadius(const Shape& shape);

/// The largest of dir . x over the shape's points x (shape frame): how far the shape reaches
/// from its centre along `dir` (a unit vector).
double supportLocal(const Shape& shape, const Eigen::Vector3d& dir);

/// The first parameter t >= 0 at which the ray origin + t dir (shape frame) is inside the
/// shape; nothing when the ray misses it. `dir` need not be a unit vector.
std::optional<double> rayEntryLocal(const Shape& shape, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& dir);

/// Volume in m^3.
double shapeVolume(const Shape& shape);

/// Principal moments of inertia about the centre (shape axes) of a solid of uniform density.
Eigen::Vector3d solidInertiaDiagonal(const Shape& shape, double mass);

/// A sphere-swept segment a-b (shape frame) that contains the shape: a sphere is itself, a
/// capsule too, a cylinder its axis with its radius, a box a segment along its longest edge
/// whose radius covers the corners.
struct BoundingCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};
BoundingCapsule boundingCapsule(const Shape& shape);

/// "box", "sphere", "cylinder" or "capsule" (the scenario's and the recording's word).
const char* shapeTypeName(ShapeType type);

}  // namespace relact
