#pragma once
/// @file
/// The collision verdict of a URDF gripper's candidate: the grasp pose, the closing motion
/// along the joint path and the approach.

#include <optional>
#include <vector>

#include "planner/grasp_candidate.h"
#include "planner/plan_params.h"
#include "planner/planner_model.h"

namespace grasp::planner {

/// The collision verdict of a candidate of the model's URDF gripper, in order (each part also
/// against the table):
/// - the grasp pose with the contact links backed off: a jaw at the pad gap width + 2
///   clearance; a hand with each touching finger moved back along its path so that its
///   touching links move by at most the clearance, the other fingers where they stopped;
/// - the approach: the open gripper at the grasp pose and every approach_step from the
///   standoff (kCollisionApproach);
/// - a jaw's closing motion by conservative advancement of its moving links (kCollisionGrasp):
///   the pads from the open joints to the backed-off grasp, the other links on to the touch.
///   A hand's fingers were advanced the same way by the sampler, which rejects one whose
///   other links touch.
/// @returns nullopt when free, else kTable, kCollisionGrasp, kCollisionApproach or
/// kCollisionObstacle.
/// @pre the model's gripper is a URDF gripper and the candidate one of its samplers'.
std::optional<Rejection> CheckKinematicCollision(const PlannerModel& model,
                                                 const GraspCandidate& candidate,
                                                 const CollisionParams& params);

/// A URDF gripper's shapes in G at the grasp, as CheckKinematicCollision checks them: a jaw's
/// pads backed off to the width plus twice the clearance, a hand's touching fingers backed off
/// by the clearance along their paths.
std::vector<gripper::CollisionShape> KinematicGraspShapes(const PlannerModel& model,
                                                          const GraspCandidate& candidate,
                                                          const CollisionParams& params);

}  // namespace grasp::planner
