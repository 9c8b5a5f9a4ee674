#include "evaluator/disturbance.h"

#include <limits>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "geometry/convex_hull.h"

namespace grasp::evaluator {
namespace {

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

/// Mesh vertices inside the region, ascending.
std::vector<int> SelectVertices(const ObjectModel& model, const TaskRegion& region) {
  const Points3& p_OV = model.mesh.vertices;
  const int num_vertices = model.mesh.num_vertices();
  std::vector<int> selected;
  switch (region.kind) {
    case TaskRegion::Kind::kAll:
      selected.resize(num_vertices);
      std::iota(selected.begin(), selected.end(), 0);
      break;
    case TaskRegion::Kind::kBox:
      if (!Finite(region.box_min) || !Finite(region.box_max)) {
        throw std::invalid_argument("task region box: corners must be finite");
      }
      if ((region.box_min.array() > region.box_max.array()).any()) {
        throw std::invalid_argument(
            "task region box: the first corner must not exceed the second in any coordinate");
      }
      for (int v = 0; v < num_vertices; ++v) {
        const Eigen::Vector3d p = p_OV.row(v).transpose();
        if ((p.array() >= region.box_min.array()).all() &&
            (p.array() <= region.box_max.array()).all()) {
          selected.push_back(v);
        }
      }
      break;
    case TaskRegion::Kind::kSphere:
      if (!Finite(region.center) || !std::isfinite(region.radius) || region.radius < 0.0) {
        throw std::invalid_argument(
            "task region sphere: centre must be finite and radius finite and >= 0");
      }
      for (int v = 0; v < num_vertices; ++v) {
        if ((p_OV.row(v).transpose() - region.center).norm() <= region.radius) {
          selected.push_back(v);
        }
      }
      break;
    case TaskRegion::Kind::kVertices:
      for (int v : region.vertices) {
        if (v < 0 || v >= num_vertices) {
          std::ostringstream out;
          out << "task region: vertex index " << v << " is out of range (mesh has " << num_vertices
              << " vertices)";
          throw std::invalid_argument(out.str());
        }
      }
      selected = region.vertices;
      std::sort(selected.begin(), selected.end());
      selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
      break;
  }
  if (selected.empty()) throw std::invalid_argument("task region contains no mesh vertex");
  return selected;
}

}  // namespace

std::vector<int> ExtremeEligiblePoints(const DisturbanceSet& set, const Eigen::Vector3d& u,
                                       int around) {
  around = std::max(1, around);
  const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  std::vector<double> cosines(around), sines(around);
  for (int j = 0; j < around; ++j) {
    cosines[j] = std::cos(2.0 * M_PI * j / around);
    sines[j] = std::sin(2.0 * M_PI * j / around);
  }
  std::vector<int> best(around, -1);
  std::vector<double> reach(around, -std::numeric_limits<double>::infinity());
  for (int i = 0; i < set.size(); ++i) {
    if (!set.Eligible(i, u)) continue;
    const Eigen::Vector3d p = set.p_RV.row(i).transpose();
    const double x = p.dot(e1), y = p.dot(e2);
    for (int j = 0; j < around; ++j) {
      const double along = cosines[j] * x + sines[j] * y;
      if (along > reach[j]) {
        reach[j] = along;
        best[j] = i;
      }
    }
  }
  best.erase(std::remove(best.begin(), best.end(), -1), best.end());
  std::sort(best.begin(), best.end());
  best.erase(std::unique(best.begin(), best.end()), best.end());
  return best;
}

DisturbanceSet BuildDisturbanceSet(const ObjectModel& model, const DisturbanceParams& params) {
  if (std::isnan(params.mu_d) || params.mu_d < 0.0) {
    std::ostringstream out;
    out << "mu_disturbance must be >= 0 or inf (got " << params.mu_d << ")";
    throw std::invalid_argument(out.str());
  }
  const std::vector<int> vertices = SelectVertices(model, params.region);
  const int num_points = static_cast<int>(vertices.size());

  DisturbanceSet set;
  set.mesh_vertex = vertices;
  set.unrestricted = std::isinf(params.mu_d);
  set.half_angle = std::atan(params.mu_d);
  set.cos_half_angle = set.unrestricted ? -1.0 : 1.0 / std::sqrt(1.0 + params.mu_d * params.mu_d);

  // points relative to the torque origin, with their cone axes
  set.p_RV.resize(num_points, 3);
  set.cone_offsets.assign(1, 0);
  int num_axes = 0;
  for (int v : vertices) num_axes += model.cones.num_axes(v);
  set.cone_axes.resize(num_axes, 3);
  int axis = 0;
  for (int i = 0; i < num_points; ++i) {
    const int v = vertices[i];
    set.p_RV.row(i) = model.mesh.vertices.row(v) - model.p_OR.transpose();
    for (int a = model.cones.offsets[v]; a < model.cones.offsets[v + 1]; ++a) {
      set.cone_axes.row(axis++) = model.cones.axes.row(a);
    }
    set.cone_offsets.push_back(axis);
  }
  set.r_max = num_points > 0 ? set.p_RV.rowwise().norm().maxCoeff() : 0.0;
  {
    std::vector<std::pair<double, int>> order(num_points);
    for (int i = 0; i < num_points; ++i) order[i] = {-set.p_RV.row(i).norm(), i};
    std::sort(order.begin(), order.end());
    for (const auto& [negative_distance, i] : order) set.by_distance.push_back(i);
  }

  // hull points: the model's hull when every vertex is in the region, else a new hull
  if (params.region.kind == TaskRegion::Kind::kAll) {
    set.hull = model.hull_vertices;
    set.hull_neighbors = model.hull_neighbors;
    set.hull_triangles = model.hull_triangles;
  } else if (auto hull = geometry::ComputeConvexHull(set.p_RV)) {
    set.hull = std::move(hull->vertex_indices);
    set.hull_neighbors = std::move(hull->neighbors);
    set.hull_triangles = std::move(hull->triangles);
  } else {
    set.hull.resize(num_points);
    std::iota(set.hull.begin(), set.hull.end(), 0);
  }
  set.tree = BuildPointTree(set.p_RV, set.unrestricted ? set.hull : set.by_distance);
  if (!set.unrestricted) AddConeBounds(set.cone_axes, set.cone_offsets, set.by_distance, &set.tree);
  return set;
}

}  // namespace grasp::evaluator
