// Collision meshes: the meshed iiwa's STL files become convex hulls with fitted spheres that
// cover every vertex; contact and the planners' distances use those same spheres; visual meshes
// are kept for viewers.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "WorldTestUtil.h"
#include "world/ConvexHull.h"
#include "world/SimbodyRobot.h"
#include "world/UrdfRobot.h"

using namespace relact;
using namespace relact::internal;

namespace {

std::string meshedIiwaPath() {
  return std::string(RELACT_THIRD_PARTY_ROBOTS) + "/kuka_iiwa_meshes/model.urdf";
}

bool haveMeshedIiwa() {
  return std::filesystem::exists(meshedIiwaPath());
}

/// Every mesh vertex of a link, in the link frame, read as the loader reads them.
std::vector<Eigen::Vector3d> linkMeshVertices(const std::string& stl) {
  SimTK::PolygonalMesh mesh;
  mesh.loadFile(stl);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < mesh.getNumVertices(); ++i) out.push_back(fromSimbody(mesh.getVertexPosition(i)));
  return out;
}

}  // namespace

TEST_SUITE("world.robots") {
  TEST_CASE("convexHull and fitSpheres: a cube's hull has 8 corners, its spheres cover it") {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 8; ++i)
      points.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.1 : -0.1, i & 4 ? 0.1 : -0.1);
    points.emplace_back(0, 0, 0);  // inside: not a hull vertex
    const ConvexHull hull = convexHull(points);
    CHECK(hull.vertices.size() == 8);
    CHECK(hull.triangles.size() == 12);
    const std::vector<FittedSphere> spheres = fitSpheres(hull);
    CHECK(spheres.size() > 1);  // a long bar: more than one sphere
    for (const Eigen::Vector3d& p : points) {
      double worst = 1e9;
      for (const FittedSphere& s : spheres) worst = std::min(worst, (p - s.center).norm() - s.radius);
      CHECK(worst <= 1e-9);
    }
    // Not much fatter than the bar: the half-diagonal of its cross-section is 0.141.
    for (const FittedSphere& s : spheres) CHECK(s.radius < 0.2);
    CHECK_THROWS(convexHull({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}));
  }

  TEST_CASE("the meshed iiwa: every STL becomes a hull with spheres covering all its vertices" *
            doctest::skip(!haveMeshedIiwa())) {
    const auto start = std::chrono::steady_clock::now();
    const RobotDescription robot = loadRobotDescription(meshedIiwaPath());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const std::string& w : robot.warnings) MESSAGE(w);
    for (const std::string& w : robot.warnings) CHECK(w.find("mesh") == std::string::npos);
    REQUIRE(robot.links.size() == 8);
    const auto model = buildKinematicModel(robot, {});
    const std::string folder = std::filesystem::path(meshedIiwaPath()).parent_path().string();
    for (int l = 0; l < 8; ++l) {
      CAPTURE(l);
      REQUIRE(robot.links[l].hulls.size() == 1);
      std::vector<const CollisionBody*> spheres;
      for (const CollisionBody& b : model->collisionBodies())
        if (b.link == l) spheres.push_back(&b);
      CHECK(spheres.size() >= 1);
      CHECK(spheres.size() <= 8);
      double worst = -1e9, fattest = 0;
      for (const Eigen::Vector3d& p :
           linkMeshVertices(folder + "/meshes/link_" + std::to_string(l) + ".stl")) {
        double inside = 1e9;
        for (const CollisionBody* s : spheres) inside = std::min(inside, (p - s->a).norm() - s->radius);
        worst = std::max(worst, inside);
      }
      for (const CollisionBody* s : spheres) fattest = std::max(fattest, s->radius);
      CHECK(worst <= 1e-9);  // covered
      std::printf("link %d: %d hull vertices, %zu spheres, largest radius %.3f m\n", l,
                  static_cast<int>(robot.links[l].hulls[0].vertices.size()), spheres.size(), fattest);
      // The visual mesh is kept, with its path resolved.
      REQUIRE(robot.links[l].visuals.size() == 1);
      CHECK(robot.links[l].visuals[0].isMesh);
      CHECK(std::filesystem::exists(robot.links[l].visuals[0].meshFile));
    }
    CHECK(model->visuals().size() == 8);
    std::printf("meshed iiwa loaded in %.3f s\n", seconds);
  }
}
