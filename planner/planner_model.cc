#include "planner/planner_model.h"

#include <utility>

namespace grasp::planner {

PlannerModel::PlannerModel(evaluator::ObjectModel object, gripper::Gripper gripper)
    : object_(std::move(object)),
      gripper_(gripper::BuildGripperModel(std::move(gripper))),
      rays_(object_.mesh),
      collider_(object_.mesh),
      surface_(object_.mesh),
      solid_(object_.topology.watertight()) {}

bool PlannerModel::Inside(const Eigen::Vector3d& p_OP) const {
  return solid_ && collider_.Contains(p_OP);
}

}  // namespace grasp::planner
