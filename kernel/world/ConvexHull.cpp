#include "world/ConvexHull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace relact::internal {
namespace {

/// Collects qhull's error text (it writes to a FILE*) for the exception message.
class MemoryStream {
 public:
  MemoryStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~MemoryStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  FILE* file() const { return file_; }
  std::string text() {
    if (file_) std::fflush(file_);
    return buffer_ ? std::string(buffer_, size_) : std::string();
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_;
};

/// Smallest enclosing ball, approximately (Badoiu-Clarkson: step toward the farthest point with
/// a shrinking step; within ~1 % after a few hundred steps), then grown to cover every point.
FittedSphere enclosingBall(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d c = (lo + hi) / 2;
  auto farthest = [&](const Eigen::Vector3d& from) {
    std::size_t best = 0;
    double distance = -1;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = (points[i] - from).squaredNorm();
      if (d > distance) {
        distance = d;
        best = i;
      }
    }
    return best;
  };
  for (int i = 1; i <= 300; ++i) c += (points[farthest(c)] - c) / (i + 1.0);
  return {c, (points[farthest(c)] - c).norm()};
}

}  // namespace

ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) throw std::runtime_error("a hull needs at least 4 points");
  std::vector<coordT> coordinates;
  coordinates.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  MemoryStream errors;
  qhT qhData;
  qhT* qh = &qhData;
  qh_zero(qh, errors.file());
  char options[] = "qhull QJ Pp";
  const int status = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coordinates.data(),
                                  False, options, nullptr, errors.file());
  ConvexHull hull;
  if (status == 0) {
    std::vector<int> index(points.size(), -1);  // input point -> hull vertex
    facetT* facet;
    vertexT* vertex;
    vertexT** vertexp;
    FORALLfacets {
      Eigen::Vector3i triangle;
      int corner = 0;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        if (index[id] < 0) {
          index[id] = static_cast<int>(hull.vertices.size());
          hull.vertices.push_back(points[id]);
        }
        if (corner < 3) triangle[corner] = index[id];
        ++corner;
      }
      hull.triangles.push_back(triangle);
    }
  }
  // Outward winding: the hull's centroid is inside, behind every face.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : hull.vertices) centroid += p;
  if (!hull.vertices.empty()) centroid /= static_cast<double>(hull.vertices.size());
  for (Eigen::Vector3i& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    const Eigen::Vector3d normal = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    if (normal.dot(a - centroid) < 0) std::swap(t[1], t[2]);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (status != 0) throw std::runtime_error("qhull: " + errors.text());
  return hull;
}

std::vector<FittedSphere> fitSpheres(const ConvexHull& hull, int maxSpheres) {
  const std::vector<Eigen::Vector3d>& v = hull.vertices;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : v) mean += p;
  mean /= static_cast<double>(v.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : v) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d axis =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(2);
  double lo = 1e300, hi = -1e300, radial = 0;
  for (const Eigen::Vector3d& p : v) {
    const double s = (p - mean).dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    radial = std::max(radial, ((p - mean) - s * axis).norm());
  }
  const int count = std::clamp(static_cast<int>(std::ceil(1.5 * (hi - lo) / std::max(radial, 1e-6))),
                               1, maxSpheres);
  // The hull's edges, to cut at the slab planes: a slab's part of the hull is the hull of its
  // vertices and of the edge crossings on its two planes.
  std::set<std::pair<int, int>> edges;
  for (const Eigen::Vector3i& t : hull.triangles)
    for (int k = 0; k < 3; ++k)
      edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  std::vector<FittedSphere> spheres;
  for (int slab = 0; slab < count; ++slab) {
    const double a = lo + (hi - lo) * slab / count, b = lo + (hi - lo) * (slab + 1) / count;
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& p : v) {
      const double s = (p - mean).dot(axis);
      if (s >= a - 1e-12 && s <= b + 1e-12) points.push_back(p);
    }
    for (const auto& [i, j] : edges) {
      const double si = (v[i] - mean).dot(axis), sj = (v[j] - mean).dot(axis);
      for (double plane : {a, b})
        if ((si - plane) * (sj - plane) < 0)
          points.push_back(v[i] + (plane - si) / (sj - si) * (v[j] - v[i]));
    }
    if (!points.empty()) spheres.push_back(enclosingBall(points));
  }
  return spheres;
}

}  // namespace relact::internal
