#include "planner/grasp_collision.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/gripper_geometry.h"
#include "planner/kinematic_collision.h"

namespace grasp::planner {
namespace {

/// A representative point of each box shape (its centre), for the inside test.
bool AnyBoxCentreInside(const PlannerModel& model, const std::vector<CollisionShape>& shapes,
                        const Eigen::Isometry3d& X_OG) {
  if (!model.solid()) return false;
  for (const CollisionShape& shape : shapes) {
    if (shape.kind == ShapeKind::kMesh) continue;
    if (model.Inside(X_OG * shape.X_GS.translation())) return true;
  }
  return false;
}

}  // namespace

std::optional<Rejection> CheckShapes(const PlannerModel& model,
                                     const std::vector<CollisionShape>& shapes,
                                     const Eigen::Isometry3d& X_OG, const CollisionParams& params,
                                     Rejection reason) {
  if (params.table && FirstBelowPlane(shapes, X_OG, *params.table) >= 0) return Rejection::kTable;
  if (model.collider().FirstCollision(shapes, X_OG) >= 0) return reason;
  if (AnyBoxCentreInside(model, shapes, X_OG)) return reason;
  return std::nullopt;
}

std::vector<Eigen::Isometry3d> ApproachPoses(const Eigen::Isometry3d& X_OG,
                                             const CollisionParams& params) {
  std::vector<Eigen::Isometry3d> poses;
  const int steps = static_cast<int>(std::ceil(params.standoff / params.approach_step));
  const Eigen::Vector3d z_O = X_OG.linear().col(2);
  for (int i = steps; i >= 1; --i) {
    Eigen::Isometry3d X_OGi = X_OG;
    X_OGi.translation() -= std::min(params.standoff, i * params.approach_step) * z_O;
    poses.push_back(X_OGi);
  }
  return poses;
}

std::optional<Rejection> CheckCollision(const PlannerModel& model, const GraspCandidate& candidate,
                                        const CollisionParams& params) {
  const GripperModel& gripper = model.gripper();
  if (gripper.gripper.kinematic) return CheckKinematicCollision(model, candidate, params);
  const Eigen::Isometry3d& X_OG = candidate.X_OG;
  if (gripper.gripper.kind == GripperKind::kParallelJaw) {
    const ParallelJawParams& jaw = gripper.gripper.jaw;
    const double open_width = candidate.opening > 0.0 ? candidate.opening : jaw.max_opening;
    const double closed = std::min(candidate.width + 2.0 * params.clearance, open_width);
    if (HasBoxGeometry(gripper)) {
      // boxes: the closing stroke and the approach are exact swept boxes
      const auto grasp = JawShapes(gripper, closed, open_width);
      if (auto r = CheckShapes(model, grasp, X_OG, params, Rejection::kCollisionGrasp)) return r;
      const auto approach = JawShapes(gripper, open_width, 0.0, params.standoff);
      return CheckShapes(model, approach, X_OG, params, Rejection::kCollisionApproach);
    }
    // meshes: the closed pose, then open poses stepped along the approach
    if (auto r = CheckShapes(model, JawShapes(gripper, closed), X_OG, params,
                             Rejection::kCollisionGrasp)) {
      return r;
    }
    const auto open = JawShapes(gripper, open_width);
    if (auto r = CheckShapes(model, open, X_OG, params, Rejection::kCollisionApproach)) return r;
    for (const Eigen::Isometry3d& X_OGi : ApproachPoses(X_OG, params)) {
      if (auto r = CheckShapes(model, open, X_OGi, params, Rejection::kCollisionApproach)) {
        return r;
      }
    }
    return std::nullopt;
  }
  if (gripper.gripper.kind == GripperKind::kMultiFinger && !candidate.p_GTips.empty()) {
    const MultiFingerParams& hand = gripper.gripper.hand;
    if (auto r = CheckShapes(model, HandShapes(hand, candidate.p_GTips), X_OG, params,
                             Rejection::kCollisionGrasp)) {
      return r;
    }
    std::vector<Eigen::Vector3d> p_GOpen;
    for (const FingerParams& finger : hand.fingers) p_GOpen.push_back(finger.p_GOpen);
    const auto open = HandShapes(hand, p_GOpen);
    for (const Eigen::Isometry3d& X_OGi : ApproachPoses(X_OG, params)) {
      if (auto r = CheckShapes(model, open, X_OGi, params, Rejection::kCollisionApproach)) {
        return r;
      }
    }
  }
  return std::nullopt;
}

}  // namespace grasp::planner
