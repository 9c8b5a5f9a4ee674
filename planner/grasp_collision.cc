#include "planner/grasp_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "gripper/gripper_geometry.h"
#include "planner/kinematic_collision.h"
#include "planner/shape_collision.h"

namespace grasp::planner {
namespace {

/// A built-in hand's closing is checked against the scene's obstacles at this many points of
/// its fingertips' straight paths (URDF hands: kinematic_collision.cc).
constexpr int kHandPathSamples = 10;

}  // namespace

std::optional<Rejection> CheckCollision(const PlannerModel& model, const GraspCandidate& candidate,
                                        const CollisionParams& params) {
  const gripper::GripperModel& gripper = model.gripper();
  if (gripper.gripper.kinematic) return CheckKinematicCollision(model, candidate, params);
  const Eigen::Isometry3d& X_OG = candidate.X_OG;
  if (gripper.gripper.kind == gripper::GripperKind::kParallelJaw) {
    const gripper::ParallelJawParams& jaw = gripper.gripper.jaw;
    const double open_width = candidate.opening > 0.0 ? candidate.opening : jaw.max_opening;
    const double closed = std::min(candidate.width + 2.0 * params.clearance, open_width);
    if (gripper::HasBoxGeometry(gripper)) {
      // boxes: the closing stroke and the approach are exact swept boxes
      const auto grasp = gripper::JawShapes(gripper, closed, open_width);
      if (auto r = CheckShapes(model, grasp, X_OG, params, Rejection::kCollisionGrasp)) return r;
      const auto approach = gripper::JawShapes(gripper, open_width, 0.0, params.standoff);
      return CheckShapes(model, approach, X_OG, params, Rejection::kCollisionApproach);
    }
    // meshes: the closed pose, then open poses stepped along the approach
    if (auto r = CheckShapes(model, gripper::JawShapes(gripper, closed), X_OG, params,
                             Rejection::kCollisionGrasp)) {
      return r;
    }
    const auto open = gripper::JawShapes(gripper, open_width);
    if (auto r = CheckShapes(model, open, X_OG, params, Rejection::kCollisionApproach)) return r;
    for (const Eigen::Isometry3d& X_OGi : ApproachPoses(X_OG, params)) {
      if (auto r = CheckShapes(model, open, X_OGi, params, Rejection::kCollisionApproach)) {
        return r;
      }
    }
    // the closing stroke against the scene's obstacles, every approach_step of pad travel
    if (model.obstacles().empty()) return std::nullopt;
    const int n = std::max(2, static_cast<int>(std::ceil(0.5 * (open_width - closed) /
                                                         params.approach_step)));
    for (int k = 1; k < n; ++k) {
      const double width = open_width + (closed - open_width) * k / n;
      if (auto r = CheckObstacles(model, gripper::JawShapes(gripper, width), X_OG)) return r;
    }
    return std::nullopt;
  }
  if (gripper.gripper.kind == gripper::GripperKind::kMultiFinger && !candidate.p_GTips.empty()) {
    const gripper::MultiFingerParams& hand = gripper.gripper.hand;
    if (auto r = CheckShapes(model, gripper::HandShapes(hand, candidate.p_GTips), X_OG, params,
                             Rejection::kCollisionGrasp)) {
      return r;
    }
    std::vector<Eigen::Vector3d> p_GOpen;
    for (const gripper::FingerParams& finger : hand.fingers) p_GOpen.push_back(finger.p_GOpen);
    const auto open = gripper::HandShapes(hand, p_GOpen);
    for (const Eigen::Isometry3d& X_OGi : ApproachPoses(X_OG, params)) {
      if (auto r = CheckShapes(model, open, X_OGi, params, Rejection::kCollisionApproach)) {
        return r;
      }
    }
    // the fingertips' straight closing paths against the scene's obstacles
    if (model.obstacles().empty()) return std::nullopt;
    for (int k = 1; k < kHandPathSamples; ++k) {
      const double t = static_cast<double>(k) / kHandPathSamples;
      std::vector<Eigen::Vector3d> p_GTips;
      for (std::size_t f = 0; f < p_GOpen.size(); ++f) {
        p_GTips.push_back(p_GOpen[f] + t * (candidate.p_GTips[f] - p_GOpen[f]));
      }
      if (auto r = CheckObstacles(model, gripper::HandShapes(hand, p_GTips), X_OG)) return r;
    }
  }
  return std::nullopt;
}

std::vector<gripper::CollisionShape> GraspShapes(const PlannerModel& model,
                                                 const GraspCandidate& candidate,
                                                 const CollisionParams& params) {
  const gripper::GripperModel& gripper = model.gripper();
  if (gripper.gripper.kinematic) return KinematicGraspShapes(model, candidate, params);
  if (gripper.gripper.kind == gripper::GripperKind::kParallelJaw) {
    const double open_width =
        candidate.opening > 0.0 ? candidate.opening : gripper.gripper.jaw.max_opening;
    return gripper::JawShapes(gripper,
                              std::min(candidate.width + 2.0 * params.clearance, open_width));
  }
  if (candidate.p_GTips.empty()) return {};
  return gripper::HandShapes(gripper.gripper.hand, candidate.p_GTips);
}

double ObstacleClearance(const PlannerModel& model, const GraspCandidate& candidate,
                         const CollisionParams& params) {
  double clearance = std::numeric_limits<double>::infinity();
  if (model.obstacles().empty()) return clearance;
  for (const gripper::CollisionShape& shape : GraspShapes(model, candidate, params)) {
    for (const auto& obstacle : model.obstacles()) {
      clearance = std::min(clearance, obstacle->DistanceToShape(shape, candidate.X_OG).distance);
    }
  }
  return clearance;
}

}  // namespace grasp::planner
