// The geometry behind (on X Y): bottom heights and upper surfaces of rotated shapes.
#include <doctest/doctest.h>

#include <cmath>

#include "Resting.h"

using relact::ObjectInfo;
using relact::ShapeType;
using relact::internal::bottomHeight;
using relact::internal::restsOn;
using relact::internal::surfaceHeightAt;

namespace {

ObjectInfo box(double sx, double sy, double sz, Eigen::Vector3d pos,
               Eigen::Matrix3d rot = Eigen::Matrix3d::Identity()) {
  ObjectInfo o;
  o.name = "box";
  o.shape.type = ShapeType::Box;
  o.shape.size = Eigen::Vector3d(sx, sy, sz);
  o.pose.linear() = rot;
  o.pose.translation() = pos;
  return o;
}

ObjectInfo round(ShapeType type, double radius, double length, Eigen::Vector3d pos,
                 Eigen::Matrix3d rot = Eigen::Matrix3d::Identity()) {
  ObjectInfo o;
  o.name = "round";
  o.shape.type = type;
  o.shape.radius = radius;
  o.shape.length = length;
  o.pose.linear() = rot;
  o.pose.translation() = pos;
  return o;
}

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

const ObjectInfo kTable = box(1.0, 0.6, 0.05, {0, 0, 0});  // top at z = 0.025

}  // namespace

TEST_CASE("bottom heights of upright, tilted and lying shapes") {
  CHECK(bottomHeight(box(0.1, 0.1, 0.2, {0, 0, 1})) == doctest::Approx(0.9));
  // A cube on its edge: the corner-to-corner half diagonal of a face below the centre.
  CHECK(bottomHeight(box(0.1, 0.1, 0.1, {0, 0, 1}, about({1, 0, 0}, M_PI / 4))) ==
        doctest::Approx(1 - 0.05 * std::sqrt(2.0)));
  CHECK(bottomHeight(round(ShapeType::Sphere, 0.03, 0, {0, 0, 1})) == doctest::Approx(0.97));
  const Eigen::Matrix3d lying = about({1, 0, 0}, M_PI / 2);
  CHECK(bottomHeight(round(ShapeType::Cylinder, 0.03, 0.2, {0, 0, 1})) == doctest::Approx(0.9));
  CHECK(bottomHeight(round(ShapeType::Cylinder, 0.03, 0.2, {0, 0, 1}, lying)) ==
        doctest::Approx(0.97));
  CHECK(bottomHeight(round(ShapeType::Capsule, 0.03, 0.2, {0, 0, 1})) == doctest::Approx(0.87));
}

TEST_CASE("the upper surface under a point, and nothing beside the shape") {
  CHECK(*surfaceHeightAt(kTable, 0.4, 0.2) == doctest::Approx(0.025));
  CHECK_FALSE(surfaceHeightAt(kTable, 0.6, 0.0));
  const ObjectInfo ball = round(ShapeType::Sphere, 0.1, 0, {0, 0, 0});
  CHECK(*surfaceHeightAt(ball, 0, 0) == doctest::Approx(0.1));
  CHECK(*surfaceHeightAt(ball, 0.06, 0) == doctest::Approx(0.08));
  CHECK_FALSE(surfaceHeightAt(ball, 0.11, 0));
  // A cylinder lying along x: its surface is round across y.
  const ObjectInfo log = round(ShapeType::Cylinder, 0.1, 1.0, {0, 0, 0}, about({0, 1, 0}, M_PI / 2));
  CHECK(*surfaceHeightAt(log, 0.45, 0.06) == doctest::Approx(0.08));
  CHECK_FALSE(surfaceHeightAt(log, 0.55, 0));
  // A capsule standing up: its top is the end sphere.
  const ObjectInfo pill = round(ShapeType::Capsule, 0.1, 0.4, {0, 0, 0});
  CHECK(*surfaceHeightAt(pill, 0.06, 0) == doctest::Approx(0.28));
}

TEST_CASE("a box rests on the table when its bottom is within the tolerance of the top") {
  CHECK(restsOn(box(0.1, 0.1, 0.1, {0.2, 0.1, 0.075}), kTable, 0.01));
  CHECK(restsOn(box(0.1, 0.1, 0.1, {0.2, 0.1, 0.07}), kTable, 0.01));  // sunk 5 mm by contact
  CHECK_FALSE(restsOn(box(0.1, 0.1, 0.1, {0.2, 0.1, 0.095}), kTable, 0.01));  // 2 cm above
  CHECK_FALSE(restsOn(box(0.1, 0.1, 0.1, {0.2, 0.1, -0.075}), kTable, 0.01));  // underneath
  CHECK_FALSE(restsOn(kTable, box(0.1, 0.1, 0.1, {0.2, 0.1, 0.075}), 0.01));
}

TEST_CASE("the centre must lie over the footprint, also of a rotated support") {
  // Overhanging, centre still over the table: on. Centre past the edge: not on.
  CHECK(restsOn(box(0.1, 0.1, 0.1, {0.48, 0, 0.075}), kTable, 0.01));
  CHECK_FALSE(restsOn(box(0.1, 0.1, 0.1, {0.52, 0, 0.075}), kTable, 0.01));
  // A 1 m x 0.2 m plank turned 90 degrees about z spans y, not x.
  const ObjectInfo plank = box(1.0, 0.2, 0.05, {0, 0, 0}, about({0, 0, 1}, M_PI / 2));
  CHECK(restsOn(box(0.05, 0.05, 0.05, {0, 0.4, 0.05}), plank, 0.01));
  CHECK_FALSE(restsOn(box(0.05, 0.05, 0.05, {0.4, 0, 0.05}), plank, 0.01));
}

TEST_CASE("a sphere rests on a tilted box where the box's top is under its centre") {
  // A 1 m square slab tilted 0.2 rad about y: its upper face rises along -x.
  const ObjectInfo ramp = box(1.0, 1.0, 0.1, {0, 0, 0}, about({0, 1, 0}, 0.2));
  const double top = *surfaceHeightAt(ramp, -0.2, 0);
  CHECK(top == doctest::Approx(0.2 * std::tan(0.2) + 0.05 / std::cos(0.2)));
  CHECK(restsOn(round(ShapeType::Sphere, 0.03, 0, {-0.2, 0, top + 0.03}), ramp, 0.01));
  CHECK_FALSE(restsOn(round(ShapeType::Sphere, 0.03, 0, {-0.2, 0, top + 0.05}), ramp, 0.01));
}
