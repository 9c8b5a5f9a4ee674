#pragma once
/// @file
/// Robust scores: a kept grasp's scores under seeded perturbations of the gripper pose and of
/// friction, as Dex-Net's robust metrics are computed. Each sample moves the gripper by a small
/// random rigid motion about G, closes it onto the object again with the sampler's own closing
/// (the same opening), draws a friction coefficient, and evaluates; a sample whose closing
/// touches nothing, or is not force closure, scores 0. The robust score is a lower quantile of
/// the samples (and their mean is reported too).

#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

#include "common/param_field.h"
#include "evaluator/evaluate.h"
#include "planner/grasp_candidate.h"
#include "planner/planner_model.h"

namespace grasp::planner {

struct PlanParams;

/// How kept grasps are perturbed (PlanParams::robust).
struct RobustParams {
  int samples = 0;                 ///< perturbed evaluations per kept grasp; 0: none (off)
  double sigma_translation = 0.003;  ///< m, standard deviation of each axis of the shift, in G
  double sigma_rotation = 0.05;    ///< rad, standard deviation of each axis of the turn, in G
  double sigma_mu = 0.05;          ///< standard deviation of the friction coefficient (absolute)
  double quantile = 0.25;          ///< the robust score: this quantile of the samples' scores

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("robust_samples",
                       "Robust scores: perturbed evaluations of each kept grasp (the pose shifted "
                       "and turned about G, the gripper closed again, friction drawn; "
                       "grasps[].robust); 0: none")
                 .In(Range::Between(0, 1000))
                 .Placeholder("N"),
             &samples);
    a->Visit(FieldInfo("robust_sigma_translation",
                       "Robust scores: standard deviation of the pose shift along each axis of G")
                 .In(Range::Between(0.0, 0.1))
                 .Unit("m")
                 .Placeholder("M"),
             &sigma_translation);
    a->Visit(FieldInfo("robust_sigma_rotation",
                       "Robust scores: standard deviation of the pose turn about each axis of G")
                 .In(Range::Between(0.0, 1.0))
                 .Unit("rad")
                 .Placeholder("RAD"),
             &sigma_rotation);
    a->Visit(FieldInfo("robust_sigma_mu",
                       "Robust scores: standard deviation of the friction coefficient (drawn "
                       "values below 0 are 0)")
                 .In(Range::Between(0.0, 10.0))
                 .Placeholder("X"),
             &sigma_mu);
    a->Visit(FieldInfo("robust_quantile",
                       "Robust scores: the quantile of the samples' scores reported (0.5: the "
                       "median, 0: the worst)")
                 .In(Range::Between(0.0, 1.0))
                 .Placeholder("Q"),
             &quantile);
  }
};

/// A kept grasp's robust scores (radii in grip-force units, as the scores they perturb).
struct RobustScores {
  int samples = 0;        ///< perturbed evaluations
  int touched = 0;        ///< of them, closings that made contacts on both sides / every finger
  int force_closure = 0;  ///< of them, force closure and resisting the offset wrench
  double min_radius = 0.0;       ///< the quantile of min_radius_exact
  double epsilon = 0.0;          ///< the quantile of epsilon
  double min_radius_mean = 0.0;  ///< mean of min_radius_exact
  double epsilon_mean = 0.0;     ///< mean of epsilon
};

/// The q-quantile of `values` with linear interpolation between order statistics (numpy's
/// default): q = 0 the smallest, q = 1 the largest.
/// @pre values non-empty, 0 <= q <= 1.
double Quantile(std::vector<double> values, double q);

/// The gripper of `nominal` closed onto the object again from pose X_OG (with the friction of
/// params.eval, which a jaw's squeeze check uses), by
/// the sampler that proposed it (box jaw: ClosePads from nominal.opening; URDF jaw:
/// CloseKinematicPads from nominal.opening; hands: CloseFingers / CloseKinematicFingers). A
/// contact set, which has no gripper, keeps its contacts moved with the pose and found again by
/// a ray along each inward normal. Collision is not checked (the perturbation models where an
/// executed grasp lands).
/// @returns the candidate, or nullopt when the closing touches too little.
std::optional<GraspCandidate> RecloseAt(const PlannerModel& model, const PlanParams& params,
                                        const GraspCandidate& nominal,
                                        const Eigen::Isometry3d& X_OG);

/// What ComputeRobustScores needs besides the grasp.
struct RobustRequest {
  const PlanParams* params = nullptr;          ///< resolved (the sampler is not kAuto)
  const evaluator::DisturbanceSet* set = nullptr;
  const geometry::DirectionSet* directions = nullptr;
  const evaluator::DirectionCache* cache = nullptr;  ///< may be null or empty
};

/// params->robust.samples perturbations of `grasp`, deterministic for the plan's seed and the
/// grasp's draw and variant (so for any thread count or rank).
/// @pre params->robust.samples > 0.
RobustScores ComputeRobustScores(const PlannerModel& model, const RobustRequest& request,
                                 const GraspCandidate& grasp, evaluator::EvalWorkspace& workspace);

}  // namespace grasp::planner
