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
/// @returns nullopt when free, else kTable, kCollisionGrasp or kCollisionApproach.
/// URDF grippers: CheckKinematicCollision.
std::optional<Rejection> CheckCollision(const PlannerModel& model, const GraspCandidate& candidate,
                                        const CollisionParams& params);

/// Whether shapes posed by X_OG go below the table (kTable), or touch the object's surface or,
/// for a closed mesh, have a box centre inside it (`reason`); nullopt when free.
std::optional<Rejection> CheckShapes(const PlannerModel& model,
                                     const std::vector<CollisionShape>& shapes,
                                     const Eigen::Isometry3d& X_OG, const CollisionParams& params,
                                     Rejection reason);

/// Approach poses from the standoff to the grasp pose (excluded), every params.approach_step
/// along -z_G, farthest first.
std::vector<Eigen::Isometry3d> ApproachPoses(const Eigen::Isometry3d& X_OG,
                                             const CollisionParams& params);

}  // namespace grasp::planner
