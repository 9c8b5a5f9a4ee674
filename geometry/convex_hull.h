#pragma once
/// @file
/// 3-D convex hull of a point set (Qhull, reentrant qhull_r; nothing is printed).

#include <optional>
#include <string>
#include <vector>

#include "geometry/types.h"

namespace grasp::geometry {

/// The convex hull of a 3-D point set.
struct ConvexHull3 {
  std::vector<int> vertex_indices;  ///< hull vertices, as row indices into the input, ascending
  Triangles triangles;              ///< outward-oriented triangles, indices into the input rows
  /// Hull vertex adjacency: neighbors[i] lists positions in `vertex_indices` joined to
  /// vertex_indices[i] by a hull edge (for support-function hill climbing).
  std::vector<std::vector<int>> neighbors;
  double volume = 0.0;  ///< enclosed volume
  double area = 0.0;    ///< surface area
};

/// Computes the convex hull with Qhull (one qhull context per call: thread-safe).
/// Coplanar points on hull facets are not vertices.
/// @returns std::nullopt, with `error` set when given, if the points are fewer than 4,
///          not finite, or span less than three dimensions.
std::optional<ConvexHull3> ComputeConvexHull(const Eigen::Ref<const Points3>& points,
                                             std::string* error = nullptr);

}  // namespace grasp::geometry
