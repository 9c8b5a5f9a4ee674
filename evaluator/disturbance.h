#pragma once
/// @file
/// Where and how disturbance forces may push: the task region and the disturbance cones.

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "evaluator/object_model.h"
#include "evaluator/point_tree.h"

namespace grasp::evaluator {

/// The part of the surface where disturbances act, in O. Mesh vertices inside it are the
/// disturbance points (Theorem IV.1: vertices suffice on a polyhedron).
struct TaskRegion {
  enum class Kind { kAll, kBox, kSphere, kVertices };
  Kind kind = Kind::kAll;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();  ///< kBox: lower corner, in O
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();  ///< kBox: upper corner, in O
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   ///< kSphere: centre, in O
  double radius = 0.0;                                ///< kSphere: radius
  std::vector<int> vertices;                          ///< kVertices: mesh vertex indices
};

/// Disturbance parameters.
struct DisturbanceParams {
  /// Disturbance friction coefficient mu_d: a force may push at a vertex along u when u lies
  /// within atan(mu_d) of one of the vertex's cone axes. +infinity: every vertex is eligible
  /// for every direction (the cones do not restrict).
  double mu_d = 1.5;
  TaskRegion region;
};

/// The disturbance points with their cones, relative to the torque origin R.
struct DisturbanceSet {
  Points3 p_RV;                   ///< V x 3 points, relative to R
  std::vector<int> mesh_vertex;   ///< mesh vertex index of each row
  std::vector<int> cone_offsets;  ///< V + 1 offsets into cone_axes (compressed rows)
  Points3 cone_axes;              ///< inward unit cone axes
  bool unrestricted = false;      ///< mu_d = inf: every point eligible for every direction
  double cos_half_angle = -1.0;   ///< cos(atan(mu_d))
  double half_angle = 0.0;        ///< atan(mu_d), radians
  double r_max = 0.0;             ///< largest |p_RV| (>= every torque arm |p x u|)
  /// Rows of p_RV by decreasing |p_RV| (ties by row), for pruned searches over the points.
  std::vector<int> by_distance;
  /// Rows of p_RV that are vertices of conv(p_RV) (all rows when it is degenerate), with
  /// adjacency (positions in `hull`) for hill climbing; empty adjacency when degenerate.
  std::vector<int> hull;
  std::vector<std::vector<int>> hull_neighbors;
  Triangles hull_triangles;  ///< outward hull triangles as rows of p_RV (empty when degenerate)
  /// A ball tree over the points the exact minimum visits, its items positions in that list:
  /// `hull` when unrestricted, else `by_distance` (empty: the minimum scans them).
  PointTree tree;
  int size() const { return static_cast<int>(p_RV.rows()); }
  /// True when direction u may push at point i.
  bool Eligible(int i, const Eigen::Vector3d& u) const {
    if (unrestricted) return true;
    for (int a = cone_offsets[i]; a < cone_offsets[i + 1]; ++a) {
      if (cone_axes.row(a).dot(u) >= cos_half_angle) return true;
    }
    return false;
  }
};

/// The rows of `set` eligible for u that are farthest along `around` directions perpendicular
/// to u, evenly spaced about it (>= 1; a hyperplane's worst point for u maximises p . v for a v
/// perpendicular to u): ascending, each once; empty when no row is eligible.
std::vector<int> ExtremeEligiblePoints(const DisturbanceSet& set, const Eigen::Vector3d& u,
                                       int around);

/// Collects the mesh vertices in the region with their cones.
/// @throws std::invalid_argument if mu_d is negative or NaN, the region is malformed
///         (box corners out of order, negative radius, vertex index out of range) or holds no
///         vertex.
DisturbanceSet BuildDisturbanceSet(const ObjectModel& model, const DisturbanceParams& params);

}  // namespace grasp::evaluator
