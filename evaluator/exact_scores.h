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

/// Computes min_u S(u) exactly: 1 / max over points p, cones at p, hyperplanes k of
/// |g| cos(max(0, angle(g, e) - alpha)), g = g_k(p) (every direction allowed when unrestricted,
/// where only hull points of the set are visited).
/// @pre every beta(k) > 0.
ExactMinRadius ComputeExactMinRadius(const Hyperplanes& planes, const DisturbanceSet& set);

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
