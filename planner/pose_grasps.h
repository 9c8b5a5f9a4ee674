#pragma once
/// @file
/// Grasps at given gripper poses (another planner's, a dataset's): each pose closed onto the
/// object as the planner closes its own candidates, checked for collision and scored, in the
/// order given. This is how grasps from elsewhere are compared with ours on the same object.

#include <atomic>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/sphere_directions.h"
#include "planner/plan.h"
#include "planner/planner_model.h"

namespace grasp::planner {

/// A gripper opened fully at X_OG and closed onto the object: the pads of a jaw from its
/// maximum opening (ClosePads, CloseKinematicPads), the fingers of a hand from their open ends
/// (CloseFingers, CloseKinematicFingers). The candidate's draw is -1; a URDF gripper's
/// pre-grasp pose is params.collision.standoff behind along -z_G, as the samplers set it.
/// @returns the candidate (collision not checked), or kPadInside or kTooFewContacts (or
///          kCollisionGrasp: a URDF hand's link without contacts touched while closing).
/// @pre params resolved for the model's gripper (ResolvePlanParams); not a contact-set sampler.
struct PoseClosing {
  std::optional<GraspCandidate> candidate;
  Rejection reason = Rejection::kTooFewContacts;
};
PoseClosing CloseAtPose(const PlannerModel& model, const PlanParams& params,
                        const Eigen::Isometry3d& X_OG);

/// Poses to score.
struct PoseRequest {
  PlanParams params;  ///< the closing, collision and evaluation parameters (sampler: a gripper's)
  std::vector<Eigen::Isometry3d> X_OG;  ///< gripper frame G in O, one per grasp
  /// Directions S is tabulated on; when null, built from params.eval.directions.
  const geometry::DirectionSet* directions = nullptr;
  /// When set and it becomes true, the remaining poses are skipped and the result is marked
  /// cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

/// One pose's outcome.
struct PoseGrasp {
  /// nullopt: it closed, is collision-free, in force closure and resists the offset. Else why
  /// not: kPadInside or kTooFewContacts (did not close), kTable, kCollisionGrasp,
  /// kCollisionApproach or kCollisionObstacle (collides: not evaluated), kNotForceClosure,
  /// kOffsetNotResistible or kEvaluationFailed (evaluated).
  std::optional<Rejection> rejection;
  /// The grasp: rank = the pose's index; candidate.X_OG the pose as closed (a jaw re-centred
  /// between its touches); metrics set when evaluated (every compute_* flag on), score the
  /// params' score (0 when not evaluated).
  PlannedGrasp grasp;
  bool evaluated() const {
    return !rejection || *rejection == Rejection::kNotForceClosure ||
           *rejection == Rejection::kOffsetNotResistible ||
           *rejection == Rejection::kEvaluationFailed;
  }
};

/// What scoring the poses gives, in the request's order.
struct PoseResult {
  std::vector<PoseGrasp> grasps;  ///< one per pose, same order
  PlanStats stats;  ///< candidates (poses), collision_free, force_closure, scored, rejections
  bool cancelled = false;
};

/// Closes every pose (CloseAtPose), checks collision (CheckCollision), evaluates the rest in
/// full, in parallel over params.threads. Deterministic for any thread count.
/// @throws std::invalid_argument for invalid parameters (the message names the field) or the
///         contact-set sampler (it has no gripper to place).
PoseResult EvaluatePoses(const PlannerModel& model, const PoseRequest& request);

}  // namespace grasp::planner
