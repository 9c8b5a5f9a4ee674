#include "geometry/vertex_cones.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace grasp::geometry {
namespace {

/// The area-weighted average normal is "zero" below this fraction of the summed weights.
constexpr double kRelativeZeroAverage = 1e-9;

/// True when unit vector `n` is within the angle whose cosine is `cos_angle` of one of the
/// rows [begin, end) of `axes`.
bool NearAny(const std::vector<Eigen::Vector3d>& axes, std::size_t begin, const Eigen::Vector3d& n,
             double cos_angle) {
  for (std::size_t i = begin; i < axes.size(); ++i) {
    if (axes[i].dot(n) > cos_angle) return true;
  }
  return false;
}

}  // namespace

VertexCones ComputeVertexCones(const TriangleMesh& mesh, const VertexConeParams& params) {
  const int num_vertices = mesh.num_vertices();
  const int num_triangles = mesh.num_triangles();
  const double cos_angle = std::cos(params.distinct_angle_deg * M_PI / 180.0);

  // area vectors (twice the area times the outward normal) of the triangles
  std::vector<Eigen::Vector3d> area_vectors(num_triangles);
  for (int f = 0; f < num_triangles; ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    area_vectors[f] = (b - a).cross(c - a);
  }

  // incident triangles of each vertex, in compressed rows, ascending
  std::vector<int> first(num_vertices + 1, 0);
  for (int f = 0; f < num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) ++first[mesh.triangles(f, k) + 1];
  }
  for (int v = 0; v < num_vertices; ++v) first[v + 1] += first[v];
  std::vector<int> incident(first[num_vertices]);
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int f = 0; f < num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(f, k);
      // a triangle that repeats a vertex is listed once
      if (k > 0 && mesh.triangles(f, k - 1) == v) continue;
      if (k == 2 && mesh.triangles(f, 0) == v) continue;
      incident[fill[v]++] = f;
    }
  }

  VertexCones cones;
  cones.offsets.assign(num_vertices + 1, 0);
  std::vector<Eigen::Vector3d> axes;
  axes.reserve(2 * static_cast<std::size_t>(num_vertices));
  for (int v = 0; v < num_vertices; ++v) {
    const std::size_t begin = axes.size();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0.0;

    // the distinct inward face normals, in triangle order
    for (int i = first[v]; i < fill[v]; ++i) {
      const Eigen::Vector3d& n = area_vectors[incident[i]];
      const double length = n.norm();
      if (!(length > 0.0)) continue;
      sum += n;
      weight += length;
      const Eigen::Vector3d inward = -n / length;
      if (!NearAny(axes, begin, inward, cos_angle)) axes.push_back(inward);
    }

    // the averaged inward normal, last, unless it duplicates a face normal or vanishes
    const double length = sum.norm();
    if (length > kRelativeZeroAverage * weight && length > 0.0) {
      const Eigen::Vector3d inward = -sum / length;
      if (!NearAny(axes, begin, inward, cos_angle)) axes.push_back(inward);
    }
    cones.offsets[v + 1] = static_cast<int>(axes.size());
  }

  cones.axes.resize(static_cast<Eigen::Index>(axes.size()), 3);
  for (std::size_t i = 0; i < axes.size(); ++i) cones.axes.row(i) = axes[i].transpose();
  return cones;
}

}  // namespace grasp::geometry
