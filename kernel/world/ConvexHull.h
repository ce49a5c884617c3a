#pragma once
// The convex hull of a mesh's vertices (Debian's qhull, reentrant libqhull_r), and the set of
// spheres fitted around it that contact and the planners' distances both use.
#include <Eigen/Core>
#include <vector>

namespace relact::internal {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, outward normals
};

/// Hull of the points (joggled, so flat or duplicate points do not fail). Throws
/// std::runtime_error with qhull's message when there are fewer than 4 distinct points.
ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points);

struct FittedSphere {
  Eigen::Vector3d center;
  double radius = 0;
};

/// Spheres whose union covers the hull: the hull is cut into slabs across its principal axis,
/// thin enough (at most 2/3 of the hull's radius about that axis) that each slab's ball is at
/// most a few percent larger than the slab; at most `maxSpheres`.
std::vector<FittedSphere> fitSpheres(const ConvexHull& hull, int maxSpheres = 8);

}  // namespace relact::internal
