#include "evaluator/exact_scores.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/Geometry>

#include "common/assert.h"
#include "geometry/convex_hull.h"

namespace grasp::evaluator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Positions (into `xy`) of the 2-D convex hull vertices, strict (collinear points dropped):
/// Andrew's monotone chain.
std::vector<int> ConvexHull2d(const std::vector<Eigen::Vector2d>& xy) {
  const int n = static_cast<int>(xy.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return xy[a].x() < xy[b].x() || (xy[a].x() == xy[b].x() && xy[a].y() < xy[b].y());
  });
  if (n < 3) return order;
  auto cross = [&](int o, int a, int b) {
    return (xy[a] - xy[o]).x() * (xy[b] - xy[o]).y() - (xy[a] - xy[o]).y() * (xy[b] - xy[o]).x();
  };
  std::vector<int> chain(2 * n);
  int size = 0;
  for (int i = 0; i < n; ++i) {
    while (size >= 2 && cross(chain[size - 2], chain[size - 1], order[i]) <= 0) --size;
    chain[size++] = order[i];
  }
  for (int i = n - 2, lower = size + 1; i >= 0; --i) {
    while (size >= lower && cross(chain[size - 2], chain[size - 1], order[i]) <= 0) --size;
    chain[size++] = order[i];
  }
  chain.resize(std::max(1, size - 1));
  return chain;
}

}  // namespace

ExactMinRadius ComputeExactMinRadius(const Hyperplanes& planes, const DisturbanceSet& set) {
  GRASP_ASSERT(planes.size() == 0 || planes.beta.minCoeff() > 0.0);
  const int num_planes = planes.size();
  ExactMinRadius result;
  double best = 0.0;  // largest max_u u . g found so far
  Eigen::Vector3d best_g = Eigen::Vector3d::Zero();
  int best_axis = -1;

  // |g_k(p)| <= |c_k| + |t_k| |p| skips hyperplanes that cannot beat the best so far
  std::vector<double> c_norm(num_planes), t_norm(num_planes);
  for (int k = 0; k < num_planes; ++k) {
    c_norm[k] = planes.c.row(k).norm();
    t_norm[k] = planes.t.row(k).norm();
  }

  if (set.unrestricted) {
    // max over hull points and hyperplanes of |g_k(p)|
    for (int row : set.hull) {
      const Eigen::Vector3d p = set.p_RV.row(row).transpose();
      const double distance = p.norm();
      for (int k = 0; k < num_planes; ++k) {
        if (c_norm[k] + t_norm[k] * distance <= best) continue;
        const Eigen::Vector3d g =
            planes.c.row(k).transpose() + p.cross(planes.t.row(k).transpose());
        const double norm2 = g.squaredNorm();
        if (norm2 > best * best) {
          best = std::sqrt(norm2);
          best_g = g;
          result.point = row;
        }
      }
    }
    result.radius = best > 0.0 ? 1.0 / best : kInf;
    if (best > 0.0) result.direction = best_g / best;
    return result;
  }

  // with cones: points in decreasing |p|, pruned by the same bound
  // the set's own order when it has one (BuildDisturbanceSet), else sorted here
  std::vector<int> sorted;
  if (static_cast<int>(set.by_distance.size()) != set.size()) {
    std::vector<std::pair<double, int>> order(set.size());
    for (int i = 0; i < set.size(); ++i) order[i] = {-set.p_RV.row(i).norm(), i};
    std::sort(order.begin(), order.end());
    for (const auto& [negative_distance, i] : order) sorted.push_back(i);
  }
  const std::vector<int>& by_distance = sorted.empty() ? set.by_distance : sorted;
  const double cos_alpha = std::cos(set.half_angle);
  const double sin_alpha = std::sin(set.half_angle);
  // the bound is evaluated at distances rounded up to kBoundSteps levels of r_max
  constexpr int kBoundSteps = 64;
  const double r_scale = set.r_max > 0.0 ? set.r_max : 1.0;
  int bound_level = -1;
  double bound = kInf;
  for (const int i : by_distance) {
    const double distance = set.p_RV.row(i).norm();
    const int level = std::min(kBoundSteps, static_cast<int>(distance / r_scale * kBoundSteps) + 1);
    if (level != bound_level) {
      const double level_distance = level * r_scale / kBoundSteps;
      bound = 0.0;
      for (int k = 0; k < num_planes; ++k)
        bound = std::max(bound, c_norm[k] + t_norm[k] * level_distance);
      bound_level = level;
    }
    if (bound <= best) break;
    const Eigen::Vector3d p = set.p_RV.row(i).transpose();
    for (int k = 0; k < num_planes; ++k) {
      if (c_norm[k] + t_norm[k] * distance <= best) continue;  // |g_k(p)| cannot beat it
      const Eigen::Vector3d g = planes.c.row(k).transpose() + p.cross(planes.t.row(k).transpose());
      const double norm2 = g.squaredNorm();
      if (norm2 <= best * best) continue;  // no cone gives more than |g|
      for (int a = set.cone_offsets[i]; a < set.cone_offsets[i + 1]; ++a) {
        const Eigen::Vector3d e = set.cone_axes.row(a).transpose();
        // max over u in the cone of u . g: |g| inside, the nearest boundary ray outside
        const double along = g.dot(e);
        const double across = std::sqrt(std::max(0.0, norm2 - along * along));
        const double value = across * cos_alpha >= along * sin_alpha
                                 ? along * cos_alpha + across * sin_alpha
                                 : std::sqrt(norm2);
        if (value > best) {
          best = value;
          best_g = g;
          best_axis = a;
          result.point = i;
        }
      }
    }
  }
  if (best <= 0.0) {
    result.radius = kInf;
    return result;
  }
  result.radius = 1.0 / best;
  const Eigen::Vector3d e = set.cone_axes.row(best_axis).transpose();
  const double along = best_g.dot(e);
  const Eigen::Vector3d perpendicular = best_g - along * e;
  const double across = perpendicular.norm();
  if (across * cos_alpha >= along * sin_alpha && across > 0.0) {
    // the worst direction lies on the cone boundary, turned from e towards g
    result.direction = cos_alpha * e + sin_alpha * perpendicular / across;
  } else {
    result.direction = best_g.normalized();
  }
  return result;
}

/// The hull's edges with their two faces, and the faces' normals, for silhouettes.
struct HullEdges {
  std::vector<std::array<int, 4>> edges;  // vertex a, vertex b, face 1, face 2
  Points3 face_normals;
};

HullEdges CollectHullEdges(const DisturbanceSet& set) {
  HullEdges out;
  const Triangles& triangles = set.hull_triangles;
  out.face_normals.resize(triangles.rows(), 3);
  std::vector<std::array<int, 3>> directed;  // min vertex, max vertex, face
  directed.reserve(3 * triangles.rows());
  for (int f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = set.p_RV.row(triangles(f, 0)).transpose();
    const Eigen::Vector3d b = set.p_RV.row(triangles(f, 1)).transpose();
    const Eigen::Vector3d c = set.p_RV.row(triangles(f, 2)).transpose();
    out.face_normals.row(f) = (b - a).cross(c - a).transpose();
    for (int e = 0; e < 3; ++e) {
      const int v0 = triangles(f, e), v1 = triangles(f, (e + 1) % 3);
      directed.push_back({std::min(v0, v1), std::max(v0, v1), f});
    }
  }
  std::sort(directed.begin(), directed.end());
  for (size_t i = 0; i + 1 < directed.size(); ++i) {
    if (directed[i][0] == directed[i + 1][0] && directed[i][1] == directed[i + 1][1]) {
      out.edges.push_back({directed[i][0], directed[i][1], directed[i][2], directed[i + 1][2]});
      ++i;
    }
  }
  return out;
}

double ComputeExactVolume(const Hyperplanes& planes, const DisturbanceSet& set) {
  GRASP_ASSERT(set.unrestricted);
  GRASP_ASSERT(planes.size() == 0 || planes.beta.minCoeff() > 0.0);
  // G = {g_k(p)}: p -> c_k + p x t_k flattens space along t_k, so per hyperplane only the
  // points on the hull's silhouette seen along t_k can be extreme (with no hull: the
  // extreme points of the projection, by a 2-D hull)
  std::vector<Eigen::Vector3d> g_points;
  const bool silhouettes = set.hull_triangles.rows() > 0;
  const HullEdges hull_edges = silhouettes ? CollectHullEdges(set) : HullEdges{};
  std::vector<Eigen::Vector2d> xy(set.hull.size());
  std::vector<double> face_side(set.hull_triangles.rows());
  std::vector<int> mark(set.size(), -1);
  for (int k = 0; k < planes.size(); ++k) {
    const Eigen::Vector3d c = planes.c.row(k).transpose();
    const Eigen::Vector3d t = planes.t.row(k).transpose();
    const double t_norm = t.norm();
    if (t_norm * set.r_max <= 1e-14 * c.norm()) {
      g_points.push_back(c);
      continue;
    }
    if (silhouettes) {
      for (size_t f = 0; f < face_side.size(); ++f)
        face_side[f] = hull_edges.face_normals.row(f).dot(t);
      for (const auto& [a, b, f1, f2] : hull_edges.edges) {
        if ((face_side[f1] > 0.0) == (face_side[f2] > 0.0) && face_side[f1] != 0.0 &&
            face_side[f2] != 0.0) {
          continue;
        }
        for (int row : {a, b}) {
          if (mark[row] == k) continue;
          mark[row] = k;
          g_points.push_back(c + set.p_RV.row(row).transpose().cross(t));
        }
      }
      continue;
    }
    const Eigen::Vector3d axis = t / t_norm;
    const Eigen::Vector3d e1 = axis.unitOrthogonal();
    const Eigen::Vector3d e2 = axis.cross(e1);
    for (size_t j = 0; j < set.hull.size(); ++j) {
      const Eigen::Vector3d p = set.p_RV.row(set.hull[j]).transpose();
      xy[j] = Eigen::Vector2d(p.dot(e1), p.dot(e2));
    }
    for (int j : ConvexHull2d(xy)) {
      const Eigen::Vector3d p = set.p_RV.row(set.hull[j]).transpose();
      g_points.push_back(c + p.cross(t));
    }
  }
  Points3 g(static_cast<int>(g_points.size()), 3);
  for (size_t i = 0; i < g_points.size(); ++i) g.row(i) = g_points[i].transpose();

  // the enclosed region is the polar of conv(G): its vertices are n / b for the facets
  // n . x <= b of conv(G)
  const auto hull = geometry::ComputeConvexHull(g);
  if (!hull) return -1.0;
  Points3 polar(hull->triangles.rows(), 3);
  int num_polar = 0;
  for (int f = 0; f < hull->triangles.rows(); ++f) {
    const Eigen::Vector3d a = g.row(hull->triangles(f, 0)).transpose();
    const Eigen::Vector3d b = g.row(hull->triangles(f, 1)).transpose();
    const Eigen::Vector3d c = g.row(hull->triangles(f, 2)).transpose();
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    // slivers of a triangulated facet carry no reliable plane; their siblings do
    if (normal.norm() <= 1e-12 * (b - a).norm() * (c - a).norm()) continue;
    const Eigen::Vector3d n = normal.normalized();
    const double offset = n.dot(a);
    if (!(offset > 0.0)) return -1.0;  // the origin is not inside conv(G)
    polar.row(num_polar++) = (n / offset).transpose();
  }
  const auto polar_hull = geometry::ComputeConvexHull(polar.topRows(num_polar));
  return polar_hull ? polar_hull->volume : -1.0;
}

double ComputeQuadratureVolume(const Surface& surface,
                               const Eigen::Ref<const Eigen::VectorXd>& weights) {
  GRASP_ASSERT(surface.radius.size() == weights.size());
  GRASP_ASSERT(surface.radius.allFinite());
  double volume = 0.0;
  for (Eigen::Index d = 0; d < surface.radius.size(); ++d) {
    volume += std::pow(surface.radius(d), 3) * weights(d);
  }
  return volume / 3.0;
}

}  // namespace grasp::evaluator
