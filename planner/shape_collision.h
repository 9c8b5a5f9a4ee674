#pragma once
/// @file
/// Collision shapes of a gripper against the model's object and support plane, and the poses
/// of a straight approach: what the collision verdicts of every gripper (grasp_collision.h,
/// kinematic_collision.h) are made of.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "gripper/collision.h"
#include "planner/grasp_candidate.h"
#include "planner/plan_params.h"
#include "planner/planner_model.h"

namespace grasp::planner {

/// Whether shapes posed by X_OG go below the table (kTable), meet the object (`reason`: its
/// surface, or inside a closed mesh) or a scene obstacle (kCollisionObstacle); nullopt when
/// free.
std::optional<Rejection> CheckShapes(const PlannerModel& model,
                                     const std::vector<gripper::CollisionShape>& shapes,
                                     const Eigen::Isometry3d& X_OG, const CollisionParams& params,
                                     Rejection reason);

/// Whether shapes posed by X_OG meet a scene obstacle (kCollisionObstacle; the broad phase
/// first); nullopt when free or without obstacles. CheckShapes's last test.
std::optional<Rejection> CheckObstacles(const PlannerModel& model,
                                        const std::vector<gripper::CollisionShape>& shapes,
                                        const Eigen::Isometry3d& X_OG);

/// Approach poses from the standoff to the grasp pose (excluded), every params.approach_step
/// along -z_G, farthest first.
std::vector<Eigen::Isometry3d> ApproachPoses(const Eigen::Isometry3d& X_OG,
                                             const CollisionParams& params);

}  // namespace grasp::planner
