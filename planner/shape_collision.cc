#include "planner/shape_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace grasp::planner {
namespace {

/// A sphere (centre in O, radius) enclosing the shape posed by X_OG.
std::pair<Eigen::Vector3d, double> BoundingSphere(const gripper::CollisionShape& shape,
                                                  const Eigen::Isometry3d& X_OG) {
  const Eigen::Vector3d centre_O = X_OG * shape.X_GS.translation();
  switch (shape.kind) {
    case gripper::ShapeKind::kBox:
      return {centre_O, 0.5 * shape.size.norm()};
    case gripper::ShapeKind::kSphere:
      return {centre_O, shape.size.x()};
    case gripper::ShapeKind::kCapsule:
      return {centre_O, shape.size.x() + 0.5 * shape.size.y()};
    case gripper::ShapeKind::kCylinder:
      return {centre_O, std::hypot(shape.size.x(), 0.5 * shape.size.y())};
    case gripper::ShapeKind::kMesh:
      break;
  }
  return {centre_O, shape.mesh != nullptr ? shape.mesh->bounding_radius()
                                          : std::numeric_limits<double>::infinity()};
}

}  // namespace

std::optional<Rejection> CheckShapes(const PlannerModel& model,
                                     const std::vector<gripper::CollisionShape>& shapes,
                                     const Eigen::Isometry3d& X_OG, const CollisionParams& params,
                                     Rejection reason) {
  if (params.table && gripper::FirstBelowPlane(shapes, X_OG, *params.table) >= 0) {
    return Rejection::kTable;
  }
  // solids: a shape inside the object, or the object inside a closed mesh shape, collides too
  if (model.collider().FirstCollision(shapes, X_OG) >= 0) return reason;
  return CheckObstacles(model, shapes, X_OG);
}

std::optional<Rejection> CheckObstacles(const PlannerModel& model,
                                        const std::vector<gripper::CollisionShape>& shapes,
                                        const Eigen::Isometry3d& X_OG) {
  if (model.obstacles().empty()) return std::nullopt;
  // broad phase: an obstacle whose box no shape's bounding sphere reaches is not tested
  std::vector<std::pair<Eigen::Vector3d, double>> spheres;
  for (const gripper::CollisionShape& shape : shapes)
    spheres.push_back(BoundingSphere(shape, X_OG));
  for (std::size_t i = 0; i < model.obstacles().size(); ++i) {
    // (named references: a lambda may not capture structured bindings in C++17)
    const Eigen::Vector3d& lower = model.obstacle_boxes()[i].first;
    const Eigen::Vector3d& upper = model.obstacle_boxes()[i].second;
    const bool near = std::any_of(spheres.begin(), spheres.end(), [&](const auto& sphere) {
      const Eigen::Vector3d gap =
          (lower - sphere.first).cwiseMax(sphere.first - upper).cwiseMax(0.0);
      return gap.norm() <= sphere.second * (1.0 + 1e-9) + 1e-12;
    });
    if (near && model.obstacles()[i]->FirstCollision(shapes, X_OG) >= 0) {
      return Rejection::kCollisionObstacle;
    }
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
