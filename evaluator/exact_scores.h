#pragma once
/// @file
/// Scores of S without a direction grid (math note 3.1 and 3.3).

#include <Eigen/Core>

#include "evaluator/disturbance.h"
#include "evaluator/surface.h"

namespace grasp::evaluator {

/// The exact minimum of S over all unit directions.
struct ExactMinRadius {
  double radius = 0.0;                                  ///< min_u S(u)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< a minimising u, in O
  int point = -1;                                       ///< row of the DisturbanceSet attaining it
};

/// How ComputeExactMinRadius visits the points; both give the same result, bit for bit.
enum class ExactMinStrategy {
  kTree,  ///< branch and bound over the set's tree (a scan when the set has none)
  kScan,  ///< every point in order, pruned by |p| only (the reference)
};

/// Computes min_u S(u) exactly: 1 / max over points p, cones at p, hyperplanes k of
/// |g| cos(max(0, angle(g, e) - alpha)), g = g_k(p) (every direction allowed when unrestricted,
/// where only hull points of the set are visited). Ties go to the first point in the set's
/// order (`hull`, or `by_distance` with cones), then the first plane and cone axis.
/// @pre every beta(k) > 0.
ExactMinRadius ComputeExactMinRadius(const Hyperplanes& planes, const DisturbanceSet& set,
                                     ExactMinStrategy strategy = ExactMinStrategy::kTree);

/// The exact volume enclosed by S when the cones do not restrict: the volume of the polytope
/// {f : g_k(p) . f <= 1 for all k, p} (math note 3.3), via two 3-D hulls.
/// @pre set.unrestricted and every beta(k) > 0.
/// @returns a negative value if the hulls are degenerate.
double ComputeExactVolume(const Hyperplanes& planes, const DisturbanceSet& set);

/// Quadrature of the enclosed volume, (1/3) sum_u S(u)^3 w_u.
/// @pre the surface is closed; weights sum to 4 pi.
double ComputeQuadratureVolume(const Surface& surface,
                               const Eigen::Ref<const Eigen::VectorXd>& weights);

}  // namespace grasp::evaluator
