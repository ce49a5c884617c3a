#include "Resting.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relact::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The parameter interval [enter, leave] of a ray inside a shape; empty when enter > leave.
struct Interval {
  double enter = -kInf;
  double leave = kInf;
  bool empty() const { return enter > leave; }
  void intersect(const Interval& o) {
    enter = std::max(enter, o.enter);
    leave = std::min(leave, o.leave);
  }
};

constexpr Interval kMiss{kInf, -kInf};

/// The slab lo <= o + t d <= hi along one axis.
Interval slab(double o, double d, double lo, double hi) {
  if (std::abs(d) < 1e-12) return (o < lo || o > hi) ? kMiss : Interval{};
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  return {a, b};
}

/// Where a t^2 + 2 b t + c <= 0 (the inside of a round shape along the ray).
Interval quadratic(double a, double b, double c) {
  if (a < 1e-12) return c > 0 ? kMiss : Interval{};
  const double disc = b * b - a * c;
  if (disc < 0) return kMiss;
  const double root = std::sqrt(disc);
  return {(-b - root) / a, (-b + root) / a};
}

Interval sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r) {
  return quadratic(d.squaredNorm(), o.dot(d), o.squaredNorm() - r * r);
}

/// A cylinder of radius r around local z, between z = -h and z = h.
Interval cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h) {
  Interval side = quadratic(d.head<2>().squaredNorm(), o.head<2>().dot(d.head<2>()),
                            o.head<2>().squaredNorm() - r * r);
  side.intersect(slab(o.z(), d.z(), -h, h));
  return side;
}

Interval box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half) {
  Interval in;
  for (int i = 0; i < 3; ++i) in.intersect(slab(o[i], d[i], -half[i], half[i]));
  return in;
}

/// The first parameter t >= 0 at which the ray o + t d (shape's frame) enters the shape.
std::optional<double> entry(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  Interval in;
  switch (s.type) {
    case ShapeType::Box:
      in = box(o, d, s.size / 2);
      break;
    case ShapeType::Sphere:
      in = sphere(o, d, s.radius);
      break;
    case ShapeType::Cylinder:
      in = cylinder(o, d, s.radius, s.length / 2);
      break;
    case ShapeType::Capsule: {
      // The union of the axis segment's cylinder and its two end spheres: the earliest entry.
      const Eigen::Vector3d end(0, 0, s.length / 2);
      std::optional<double> first;
      for (const Interval& part : {cylinder(o, d, s.radius, s.length / 2),
                                   sphere(o - end, d, s.radius), sphere(o + end, d, s.radius)})
        if (!part.empty() && part.leave >= 0)
          first = std::min(first.value_or(kInf), std::max(part.enter, 0.0));
      return first;
    }
  }
  if (in.empty() || in.leave < 0) return std::nullopt;
  return std::max(in.enter, 0.0);
}

double boundingRadius(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return s.size.norm() / 2;
    case ShapeType::Sphere:
      return s.radius;
    case ShapeType::Cylinder:
      return std::hypot(s.radius, s.length / 2);
    case ShapeType::Capsule:
      return s.radius + s.length / 2;
  }
  return 0;
}

}  // namespace

double bottomHeight(const ObjectInfo& object) {
  const Shape& s = object.shape;
  const Eigen::Matrix3d R = object.pose.rotation();
  const double centre = object.pose.translation().z();
  // The shape's extent below its centre along world z: its support in direction -z.
  const double axisZ = std::abs(R(2, 2));
  switch (s.type) {
    case ShapeType::Box:
      return centre - R.row(2).cwiseAbs().dot(s.size / 2);
    case ShapeType::Sphere:
      return centre - s.radius;
    case ShapeType::Cylinder:
      return centre - axisZ * s.length / 2 - s.radius * std::sqrt(std::max(0.0, 1 - axisZ * axisZ));
    case ShapeType::Capsule:
      return centre - axisZ * s.length / 2 - s.radius;
  }
  return centre;
}

std::optional<double> surfaceHeightAt(const ObjectInfo& object, double x, double y) {
  const double startZ = object.pose.translation().z() + boundingRadius(object.shape) + 1.0;
  const Eigen::Isometry3d toLocal = object.pose.inverse();
  const Eigen::Vector3d origin = toLocal * Eigen::Vector3d(x, y, startZ);
  const Eigen::Vector3d down = toLocal.linear() * Eigen::Vector3d(0, 0, -1);
  const std::optional<double> t = entry(object.shape, origin, down);
  if (!t) return std::nullopt;
  return startZ - *t;
}

bool restsOn(const ObjectInfo& x, const ObjectInfo& y, double tolerance) {
  const Eigen::Vector3d c = x.pose.translation();
  const std::optional<double> top = surfaceHeightAt(y, c.x(), c.y());
  return top && std::abs(bottomHeight(x) - *top) <= tolerance;
}

}  // namespace relact::internal
