#pragma once
/// @file
/// The unit grasp wrench space P = conv{w_ij} as merged 6-D hyperplanes (Qhull, qhull_r).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/types.h"

namespace grasp::evaluator {

/// Outcome of ComputeWrenchHull.
enum class WrenchHullStatus {
  kOk,            ///< hyperplanes computed
  kRankDeficient, ///< the wrenches span fewer than 6 dimensions (e.g. two hard contacts)
  kFailed,        ///< Qhull failed otherwise (message says why)
};

/// Parameters of ComputeWrenchHull.
struct WrenchHullParams {
  /// Torque coordinates are multiplied by this before hulling (conditioning; epsilon uses
  /// 1 / r_max). Hyperplanes are reported in these scaled coordinates.
  double torque_scale = 1.0;
  /// Facets whose unit normals differ by less than this (Euclidean) and whose offsets differ by
  /// less than this times the largest offset are merged into one hyperplane.
  double merge_tolerance = 1e-7;
  bool compute_volume = true;  ///< also compute the 6-D volume
};

/// P in scaled wrench coordinates ws = [f ; torque_scale * tau]: ws in P iff
/// normals.row(k) . ws <= offsets(k) for every k. Normals are unit and outward.
struct WrenchHull {
  WrenchHullStatus status = WrenchHullStatus::kFailed;
  std::string message;        ///< why, when status != kOk (Qhull's text is never printed)
  double torque_scale = 1.0;  ///< the scale the hull was built with
  Wrenches normals;           ///< H x 6 unit outward normals a_k (scaled coordinates)
  Eigen::VectorXd offsets;    ///< H offsets beta_k (> 0 for all k iff force closure)
  /// Dual graph: neighbors[k] lists the hyperplanes sharing a ridge with hyperplane k.
  std::vector<std::vector<int>> neighbors;
  double volume = 0.0;        ///< 6-D volume of P in scaled coordinates (when computed)
  int num_qhull_facets = 0;   ///< facets Qhull reported before our merging
  int num_hyperplanes() const { return static_cast<int>(offsets.size()); }
};

/// Computes the merged facet hyperplanes of conv(wrenches) with a fresh Qhull context
/// (thread-safe), Qhull's own coplanar-facet merging, and a final merge of facets that share a
/// hyperplane within `merge_tolerance`. Never prints; never throws for degenerate input.
WrenchHull ComputeWrenchHull(const Eigen::Ref<const Wrenches>& wrenches,
                             const WrenchHullParams& params = {});

}  // namespace grasp::evaluator
