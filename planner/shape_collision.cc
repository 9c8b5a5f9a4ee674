#include "planner/shape_collision.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace grasp::planner {

std::optional<Rejection> CheckShapes(const PlannerModel& model,
                                     const std::vector<gripper::CollisionShape>& shapes,
                                     const Eigen::Isometry3d& X_OG, const CollisionParams& params,
                                     Rejection reason) {
  if (params.table && gripper::FirstBelowPlane(shapes, X_OG, *params.table) >= 0) {
    return Rejection::kTable;
  }
  // solids: a shape inside the object, or the object inside a closed mesh shape, collides too
  if (model.collider().FirstCollision(shapes, X_OG) >= 0) return reason;
  for (const auto& obstacle : model.obstacles()) {
    if (obstacle->FirstCollision(shapes, X_OG) >= 0) return Rejection::kCollisionObstacle;
  }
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

}  // namespace grasp::planner
