#pragma once
/// @file
/// Everything the planner precomputes for one object and one gripper.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "evaluator/disturbance.h"
#include "evaluator/object_model.h"
#include "gripper/collision.h"
#include "gripper/gripper_geometry.h"
#include "planner/ray_caster.h"
#include "planner/surface_sampler.h"

namespace grasp::planner {

/// The object (evaluator model, BVHs for rays and collision, surface sampler) and the gripper,
/// built once and shared read-only by every thread.
class PlannerModel {
 public:
  /// Builds the BVHs of `object.mesh`, of the gripper's meshes and of the scene's obstacles
  /// (closed meshes in O, io::ObstaclesInO), which every collision check also tests.
  /// @throws std::invalid_argument for an invalid gripper or a mesh without area.
  PlannerModel(evaluator::ObjectModel object, gripper::Gripper gripper,
               const std::vector<geometry::TriangleMesh>& obstacles_O = {});
  PlannerModel(const PlannerModel&) = delete;
  PlannerModel& operator=(const PlannerModel&) = delete;

  const evaluator::ObjectModel& object() const { return object_; }
  const gripper::GripperModel& gripper() const { return gripper_; }
  const RayCaster& rays() const { return rays_; }
  const gripper::ObjectCollider& collider() const { return collider_; }
  /// One per scene obstacle, in O.
  const std::vector<std::unique_ptr<gripper::ObjectCollider>>& obstacles() const {
    return obstacles_;
  }
  /// Per obstacle, its axis-aligned box in O (lower, upper corners): the broad phase.
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& obstacle_boxes() const {
    return obstacle_boxes_;
  }
  const SurfaceSampler& surface() const { return surface_; }
  /// True when the mesh is closed (inside/outside is defined): the collider then also rejects
  /// gripper parts entirely inside the object (gripper::ObjectCollider::FirstCollision).
  bool solid() const { return solid_; }

  /// Whether `p_OP` is inside the closed mesh (the collider's pseudo-normal test); false when
  /// not solid().
  bool Inside(const Eigen::Vector3d& p_OP) const;

 private:
  evaluator::ObjectModel object_;
  gripper::GripperModel gripper_;
  RayCaster rays_;
  gripper::ObjectCollider collider_;
  std::vector<std::unique_ptr<gripper::ObjectCollider>> obstacles_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> obstacle_boxes_;
  SurfaceSampler surface_;
  bool solid_ = false;
};

}  // namespace grasp::planner
