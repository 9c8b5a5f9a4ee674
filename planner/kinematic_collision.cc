#include "planner/kinematic_collision.h"

#include <algorithm>
#include <limits>

#include "common/assert.h"
#include "planner/kinematic_motion.h"
#include "planner/kinematic_sampler.h"
#include "planner/shape_collision.h"

namespace grasp::planner {
namespace {

/// m: a moving link this close to the object on the closing path touches it.
constexpr double kPathTolerance = 1e-6;
/// Conservative-advancement steps of the closing path before it counts as blocked.
constexpr int kMaxPathSteps = 300;

/// The approach of the open gripper (its shapes in scratch): at the grasp pose, then from the
/// standoff.
std::optional<Rejection> CheckApproach(const PlannerModel& model, const Eigen::Isometry3d& X_OG,
                                       const CollisionParams& params,
                                       const std::vector<gripper::CollisionShape>& open) {
  if (auto r = CheckShapes(model, open, X_OG, params, Rejection::kCollisionApproach)) return r;
  for (const Eigen::Isometry3d& X_OGi : ApproachPoses(X_OG, params)) {
    if (auto r = CheckShapes(model, open, X_OGi, params, Rejection::kCollisionApproach)) return r;
  }
  return std::nullopt;
}

/// The jaw's path value at the grasp as checked: the pads backed off to the width plus twice
/// the clearance (no farther open than the opening).
double JawClearValue(const gripper::KinematicGripper& g, const GraspCandidate& candidate,
                     const CollisionParams& params, KinematicScratch* scratch) {
  const double s_open = gripper::SolvePadGap(g, candidate.opening, &scratch->fk);
  return std::max(
      s_open,
      gripper::SolvePadGap(g, std::min(candidate.width + 2.0 * params.clearance, candidate.opening),
                           &scratch->fk));
}

/// A hand's joints at the grasp as checked: touching fingers backed off by the clearance along
/// their paths.
Eigen::VectorXd HandClearJoints(const gripper::KinematicGripper& g, const GraspCandidate& candidate,
                                const CollisionParams& params) {
  Eigen::VectorXd q_a = g.q_open;
  for (int f = 0; f < static_cast<int>(g.fingers.size()); ++f) {
    const gripper::KinematicFinger& finger = g.fingers[f];
    double s = FingerPathValue(g, f, candidate.q);
    double slowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < finger.moving_links.size(); ++i) {
      const int link = finger.moving_links[i];
      const bool touches = std::find(candidate.contact_links.begin(), candidate.contact_links.end(),
                                     link) != candidate.contact_links.end();
      if (touches && finger.link_speed[i] > 0.0) slowest = std::min(slowest, finger.link_speed[i]);
    }
    if (std::isfinite(slowest)) s = std::max(0.0, s - params.clearance / slowest);
    gripper::SetFingerAlongPath(g, f, s, &q_a);
  }
  return q_a;
}

}  // namespace

std::vector<gripper::CollisionShape> KinematicGraspShapes(const PlannerModel& model,
                                                          const GraspCandidate& candidate,
                                                          const CollisionParams& params) {
  GRASP_ASSERT(model.gripper().gripper.kinematic != nullptr);
  const gripper::KinematicGripper& g = *model.gripper().gripper.kinematic;
  KinematicScratch scratch;
  if (g.kind == gripper::GripperKind::kParallelJaw) {
    PoseGripper(g, gripper::ActuatedAlongPath(g, JawClearValue(g, candidate, params, &scratch)),
                &scratch);
  } else {
    PoseGripper(g, HandClearJoints(g, candidate, params), &scratch);
  }
  return scratch.shapes_G;
}

std::optional<Rejection> CheckKinematicCollision(const PlannerModel& model,
                                                 const GraspCandidate& candidate,
                                                 const CollisionParams& params) {
  GRASP_ASSERT(model.gripper().gripper.kinematic != nullptr);
  const gripper::KinematicGripper& g = *model.gripper().gripper.kinematic;
  const Eigen::Isometry3d& X_OG = candidate.X_OG;
  KinematicScratch scratch;

  if (g.kind == gripper::GripperKind::kParallelJaw) {
    // the pads backed off to the width plus twice the clearance, then the open jaw's approach
    const double s_open = gripper::SolvePadGap(g, candidate.opening, &scratch.fk);
    const double s_clear = JawClearValue(g, candidate, params, &scratch);
    PoseGripper(g, gripper::ActuatedAlongPath(g, s_clear), &scratch);
    if (auto r = CheckShapes(model, scratch.shapes_G, X_OG, params, Rejection::kCollisionGrasp)) {
      return r;
    }
    PoseGripper(g, gripper::ActuatedAlongPath(g, s_open), &scratch);
    if (auto r = CheckApproach(model, X_OG, params, scratch.shapes_G)) return r;
    // the closing motion: the pads to the backed-off grasp, the other links to the touch
    if (!PathIsFree(model, g, X_OG, s_open, s_clear, PathLinks::kContact, kPathTolerance,
                    kMaxPathSteps, &scratch)) {
      return Rejection::kCollisionGrasp;
    }
    const double s_touch = std::max(s_clear, gripper::SolvePadGap(g, candidate.width, &scratch.fk));
    if (!PathIsFree(model, g, X_OG, s_open, s_touch, PathLinks::kOther, kPathTolerance,
                    kMaxPathSteps, &scratch)) {
      return Rejection::kCollisionGrasp;
    }
    return std::nullopt;
  }

  // hands: touching fingers backed off by the clearance along their paths
  const Eigen::VectorXd q_a = HandClearJoints(g, candidate, params);
  PoseGripper(g, q_a, &scratch);
  if (auto r = CheckShapes(model, scratch.shapes_G, X_OG, params, Rejection::kCollisionGrasp)) {
    return r;
  }
  PoseGripper(g, g.q_open, &scratch);
  return CheckApproach(model, X_OG, params, scratch.shapes_G);
}

}  // namespace grasp::planner
