#include "geometry/convex_hull.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace grasp::geometry {
namespace {

/// Below this sine of the corner angle a triangle is a sliver whose cross product has no
/// reliable direction; its orientation is then Qhull's `toporient` alone.
constexpr double kSliverSine = 1e-10;

/// Runs Qhull on `count` xyz triples and writes the outward triangles of the hull as input
/// point indices to `triangles` (3 per triangle). Qhull reports errors by longjmp to the
/// setjmp inside qh_new_qhull, so nothing here may throw or own C++ objects across that call;
/// the caller provides every buffer. Returns Qhull's exit code (0 on success).
int RunQhull(double* coordinates, int count, FILE* errfile, std::vector<int>* triangles) {
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, errfile);
  // Q5: no check of the outer planes after merging (they bound the output's precision, which
  // nothing here reads; the facets are the same, and a 1M-point hull takes 20 % less time)
  char options[] = "qhull Qt Q5";
  int exitcode = qh_new_qhull(qh, 3, count, coordinates, False, options, nullptr, errfile);
  if (exitcode == 0) {
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay || !facet->simplicial) continue;
      int ids[3];
      for (int k = 0; k < 3; ++k) {
        const vertexT* vertex = static_cast<vertexT*>(facet->vertices->e[k].p);
        ids[k] = qh_pointid(qh, vertex->point);
      }
      // the vertex set is ordered by vertex id: toporient says which way round it turns
      if (facet->toporient ^ qh_ORIENTclock) std::swap(ids[0], ids[1]);
      // check the order against the outward facet normal when the triangle is not a sliver
      const double* p0 = coordinates + 3 * ids[0];
      const double* p1 = coordinates + 3 * ids[1];
      const double* p2 = coordinates + 3 * ids[2];
      const double u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
      const double v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
      const double cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                               u[0] * v[1] - u[1] * v[0]};
      const double along =
          cross[0] * facet->normal[0] + cross[1] * facet->normal[1] + cross[2] * facet->normal[2];
      const double norm_u = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double norm_v = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (along < -kSliverSine * norm_u * norm_v) std::swap(ids[0], ids[1]);
      triangles->insert(triangles->end(), ids, ids + 3);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return exitcode;
}

/// The first line of Qhull's error text (it goes on with pages of diagnostics).
std::string FirstLine(const std::string& text) {
  const std::size_t end = text.find('\n');
  std::string line = text.substr(0, end);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
  return line;
}

void SetError(std::string* error, const std::string& message) {
  if (error) *error = message;
}

}  // namespace

std::optional<ConvexHull3> ComputeConvexHull(const Eigen::Ref<const Points3>& points,
                                             std::string* error) {
  // check the input before Qhull sees it
  const int count = static_cast<int>(points.rows());
  if (count < 4) {
    SetError(error, "convex hull needs at least 4 points, got " + std::to_string(count));
    return std::nullopt;
  }
  for (int i = 0; i < count; ++i) {
    if (!points.row(i).allFinite()) {
      SetError(error, "convex hull: point " + std::to_string(i) + " is not finite");
      return std::nullopt;
    }
  }

  // run Qhull with its messages going to a memory buffer
  std::vector<double> coordinates(3 * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) coordinates[3 * i + k] = points(i, k);
  }
  std::vector<int> flat;
  flat.reserve(6 * static_cast<std::size_t>(count));
  char* buffer = nullptr;
  std::size_t buffer_size = 0;
  FILE* errfile = open_memstream(&buffer, &buffer_size);
  if (errfile == nullptr) {
    SetError(error, "convex hull: cannot open a buffer for Qhull's messages");
    return std::nullopt;
  }
  const int exitcode = RunQhull(coordinates.data(), count, errfile, &flat);
  std::fclose(errfile);
  const std::string messages = buffer ? std::string(buffer, buffer_size) : std::string();
  std::free(buffer);
  if (exitcode != 0 || flat.empty()) {
    const bool flat_input = exitcode == qh_ERRsingular ||
                            messages.find("QH6154") != std::string::npos ||
                            messages.find("flat") != std::string::npos;
    SetError(error,
             std::string("convex hull: ") +
                 (flat_input ? "the points span less than three dimensions" : "Qhull failed") +
                 (messages.empty() ? "" : " (" + FirstLine(messages) + ")"));
    return std::nullopt;
  }

  ConvexHull3 hull;
  const int num_triangles = static_cast<int>(flat.size() / 3);
  hull.triangles.resize(num_triangles, 3);
  for (int f = 0; f < num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) hull.triangles(f, k) = flat[3 * f + k];
  }

  // hull vertices ascending, and the position of each input point among them
  hull.vertex_indices = flat;
  std::sort(hull.vertex_indices.begin(), hull.vertex_indices.end());
  hull.vertex_indices.erase(std::unique(hull.vertex_indices.begin(), hull.vertex_indices.end()),
                            hull.vertex_indices.end());
  std::vector<int> position(count, -1);
  for (std::size_t i = 0; i < hull.vertex_indices.size(); ++i) {
    position[hull.vertex_indices[i]] = static_cast<int>(i);
  }

  // adjacency from the triangle edges
  hull.neighbors.assign(hull.vertex_indices.size(), {});
  for (int f = 0; f < num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = position[hull.triangles(f, k)];
      const int b = position[hull.triangles(f, (k + 1) % 3)];
      hull.neighbors[a].push_back(b);
      hull.neighbors[b].push_back(a);
    }
  }
  for (auto& list : hull.neighbors) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  // area and volume from the triangles, tetrahedra to the mean hull vertex
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  for (int v : hull.vertex_indices) reference += points.row(v).transpose();
  reference /= static_cast<double>(hull.vertex_indices.size());
  double twice_area = 0.0, six_volume = 0.0;
  for (int f = 0; f < num_triangles; ++f) {
    const Eigen::Vector3d a = points.row(hull.triangles(f, 0)).transpose() - reference;
    const Eigen::Vector3d b = points.row(hull.triangles(f, 1)).transpose() - reference;
    const Eigen::Vector3d c = points.row(hull.triangles(f, 2)).transpose() - reference;
    twice_area += (b - a).cross(c - a).norm();
    six_volume += a.dot(b.cross(c));
  }
  hull.area = 0.5 * twice_area;
  hull.volume = six_volume / 6.0;
  return hull;
}

}  // namespace grasp::geometry
