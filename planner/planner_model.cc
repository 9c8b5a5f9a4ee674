#include "planner/planner_model.h"

#include <utility>

namespace grasp::planner {

PlannerModel::PlannerModel(evaluator::ObjectModel object, gripper::Gripper gripper,
                           const std::vector<geometry::TriangleMesh>& obstacles_O)
    : object_(std::move(object)),
      gripper_(gripper::BuildGripperModel(std::move(gripper))),
      rays_(object_.mesh),
      collider_(object_.mesh),
      surface_(object_.mesh),
      solid_(object_.topology.watertight()) {
  for (const geometry::TriangleMesh& mesh : obstacles_O) {
    obstacles_.push_back(std::make_unique<gripper::ObjectCollider>(mesh));
    obstacle_boxes_.emplace_back(mesh.vertices.colwise().minCoeff().transpose(),
                                 mesh.vertices.colwise().maxCoeff().transpose());
  }
}

bool PlannerModel::Inside(const Eigen::Vector3d& p_OP) const {
  return solid_ && collider_.Contains(p_OP);
}

}  // namespace grasp::planner
