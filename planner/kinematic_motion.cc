#include "planner/kinematic_motion.h"

#include <algorithm>
#include <limits>

namespace grasp::planner {

void PoseGripper(const KinematicGripper& gripper, const Eigen::Ref<const Eigen::VectorXd>& q_a,
                 KinematicScratch* scratch) {
  ComputeKinematics(gripper.tree(), q_a, &scratch->fk);
  PoseCollisionShapes(gripper.collision, scratch->fk.X_RL, gripper.X_GR, &scratch->shapes_G);
}

std::vector<CollisionShape> LinkShapes(const KinematicGripper& gripper, int link,
                                       const std::vector<CollisionShape>& shapes_G) {
  std::vector<CollisionShape> shapes;
  for (int i : gripper.link_shapes[link]) shapes.push_back(shapes_G[i]);
  return shapes;
}

PathClearance ComputePathClearance(const PlannerModel& model, const KinematicGripper& gripper,
                                   const Eigen::Isometry3d& X_OG, const std::vector<int>& links,
                                   const std::vector<double>& speeds,
                                   const KinematicScratch& scratch) {
  PathClearance out;
  out.step = std::numeric_limits<double>::infinity();
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < links.size(); ++k) {
    ObjectCollider::ShapeDistance nearest;
    nearest.distance = std::numeric_limits<double>::infinity();
    for (int i : gripper.link_shapes[links[k]]) {
      const ObjectCollider::ShapeDistance d =
          model.collider().DistanceToShape(scratch.shapes_G[i], X_OG);
      if (d.distance < nearest.distance) nearest = d;
      if (nearest.distance <= 0.0) break;
    }
    if (nearest.distance < least) {
      least = nearest.distance;
      out.nearest = static_cast<int>(k);
    }
    if (speeds[k] > 0.0) out.step = std::min(out.step, nearest.distance / speeds[k]);
    out.distances.push_back(nearest);
  }
  return out;
}

bool PathIsFree(const PlannerModel& model, const KinematicGripper& gripper,
                const Eigen::Isometry3d& X_OG, double s_begin, double s_end, double tolerance,
                int max_steps, KinematicScratch* scratch) {
  // the links that move along the path, with their speed bounds
  std::vector<int> links;
  std::vector<double> speeds;
  for (int l = 0; l < gripper.tree().num_links(); ++l) {
    if (gripper.link_speed[l] > 0.0 && !gripper.link_shapes[l].empty()) {
      links.push_back(l);
      speeds.push_back(gripper.link_speed[l]);
    }
  }
  if (links.empty()) return true;
  double s = s_begin;
  for (int step = 0; step < max_steps; ++step) {
    PoseGripper(gripper, ActuatedAlongPath(gripper, s), scratch);
    const PathClearance clearance =
        ComputePathClearance(model, gripper, X_OG, links, speeds, *scratch);
    if (clearance.distances[clearance.nearest].distance <= tolerance) return false;
    // nothing can touch before s + step
    s += clearance.step;
    if (s >= s_end) return true;
  }
  return false;
}

}  // namespace grasp::planner
