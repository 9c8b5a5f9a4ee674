#pragma once
/// @file
/// Grasp planning: sample candidates, reject colliding ones, score the rest with the
/// disturbance-force evaluator, merge near-duplicates and keep the best.

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "evaluator/evaluate.h"
#include "geometry/sphere_directions.h"
#include "planner/grasp_candidate.h"
#include "planner/plan_params.h"
#include "planner/planner_model.h"

namespace grasp::planner {

/// One planning run.
struct PlanRequest {
  PlanParams params;
  /// Directions S is tabulated on for the kept grasps' metrics (and for the volume score when
  /// it needs quadrature); when null, built from params.eval.directions.
  const geometry::DirectionSet* directions = nullptr;
  /// Called now and then from one thread with (draws done, draws in all), and once at the end
  /// with (all, all); may be empty.
  std::function<void(long, long)> progress;
  /// When set and it becomes true, the run stops within a candidate (or one final evaluation)
  /// and returns a result marked cancelled. May be set from a signal handler.
  const std::atomic<bool>* cancel = nullptr;
  /// Skip the hull of a candidate whose cheap upper bound on the score (min_radius, epsilon,
  /// and volume when cones restrict: evaluator/score_bound.h) is below the worst of `top` scored candidates that are
  /// pairwise at least twice duplicate_distance apart: such a candidate cannot be kept, so the
  /// kept grasps, their order and metrics are those of the unpruned search for any thread
  /// count. Only the counters of the search differ (PlanStats::pruned).
  bool prune = true;
};

/// A kept grasp.
struct PlannedGrasp {
  int rank = 0;  ///< 0 = best
  double score = 0.0;
  GraspCandidate candidate;
  evaluator::EvalResult metrics;  ///< full evaluation (every compute_* flag on)
  /// Scores under perturbation (planner/robust_score.h), when params.robust.samples > 0.
  std::optional<RobustScores> robust;
};

/// Counters and timings of a run. Timings are summed over threads (CPU seconds) except
/// `seconds` and `first_force_closure_seconds` (wall clock).
struct PlanStats {
  long draws = 0;           ///< sampler draws
  long candidates = 0;      ///< gripper poses (or contact sets) proposed
  long collision_free = 0;  ///< candidates past the collision checks
  long force_closure = 0;   ///< collision-free candidates in force closure
  long scored = 0;          ///< force closure and resisting the offset wrench
  long duplicates = 0;      ///< scored candidates merged into a better one
  /// Collision-free candidates whose score bound could not enter the top K: not evaluated,
  /// so not counted as force closure or scored (the number depends on the thread count).
  long pruned = 0;
  RejectionCounts rejections{};
  double seconds = 0.0;                       ///< the whole run
  double search_seconds = 0.0;                ///< sampling, collision and ranking evaluations
  double final_seconds = 0.0;                 ///< the kept grasps' full evaluations
  double first_force_closure_seconds = -1.0;  ///< -1 when none
  double sampling_seconds = 0.0;   ///< sampling and contact finding (rays, fingertip closing)
  double collision_seconds = 0.0;  ///< FCL checks
  double hull_seconds = 0.0;       ///< wrenches, 6-D hull, force closure (evaluator)
  double score_seconds = 0.0;      ///< surface, exact minimum, volume (evaluator)
};

/// What a run produces.
struct PlanResult {
  std::vector<PlannedGrasp> grasps;  ///< by rank
  PlanStats stats;
  bool cancelled = false;  ///< the request's cancel flag stopped it: grasps are incomplete
};

/// Plans grasps: proposes candidates with the sampler, rejects those that collide
/// (CheckCollision), ranks the rest by the score, merges near-duplicates and evaluates the kept
/// grasps in full. Deterministic: the same model, params and seed give the same grasps for any
/// thread count.
/// @throws std::invalid_argument for invalid parameters (ValidatePlanParams; the message names
///         the field), or a sampler that does not fit the gripper (ResolvePlanParams).
PlanResult Plan(const PlannerModel& model, const PlanRequest& request);

/// The score of an evaluation: min_radius_exact, volume or epsilon.
double ScoreOf(const evaluator::EvalResult& result, ScoreKind kind);

}  // namespace grasp::planner
