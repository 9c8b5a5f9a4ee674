#pragma once
/// @file
/// The collision verdict of a grasp candidate: support plane, grasp pose, closing stroke and
/// approach.

#include <optional>
#include <vector>

#include "planner/grasp_candidate.h"
#include "planner/plan_params.h"
#include "planner/planner_model.h"

namespace grasp::planner {

/// The collision verdict of a candidate of the model's gripper, in order: the support plane,
/// the gripper at the grasp pose (pads or fingertips backed off by the clearance; for box
/// grippers the whole closing stroke), then the straight approach from params.standoff along
/// -z_G with the gripper open (exact swept boxes, else steps of approach_step). A part
/// touching the surface collides; for a closed mesh so does a box whose centre is inside.
/// @returns nullopt when free, else kTable, kCollisionGrasp, kCollisionApproach or
/// kCollisionObstacle.
/// URDF grippers: CheckKinematicCollision.
std::optional<Rejection> CheckCollision(const PlannerModel& model, const GraspCandidate& candidate,
                                        const CollisionParams& params);

/// The gripper's shapes in G at the grasp, as CheckCollision checks them there: a box jaw at
/// the width plus twice the clearance (without its closing stroke), a hand with its touching
/// fingertips backed off, a URDF gripper as KinematicGraspShapes.
std::vector<gripper::CollisionShape> GraspShapes(const PlannerModel& model,
                                                 const GraspCandidate& candidate,
                                                 const CollisionParams& params);

/// m, the least distance from the gripper at the grasp (GraspShapes) to the scene's obstacles
/// (0 when touching); +inf when the model has none.
double ObstacleClearance(const PlannerModel& model, const GraspCandidate& candidate,
                         const CollisionParams& params);

}  // namespace grasp::planner
