#include "planner/kinematic_collision.h"

#include <algorithm>
#include <cmath>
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
/// A hand's closing path is checked against the scene's obstacles at this many configurations
/// between open and closed (a jaw's every approach_step of pad travel).
constexpr int kHandPathSamples = 10;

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

/// Whether the gripper meets a scene obstacle at the configurations `at(t)` for t = k / n,
/// k = 1 .. n - 1, between the open (t = 0) and the closed (t = 1) ones, which are checked
/// elsewhere. (The object is checked along the path by PathIsFree's conservative advancement;
/// obstacles are sampled.)
template <typename Configuration>
std::optional<Rejection> CheckPathObstacles(const PlannerModel& model,
                                            const gripper::KinematicGripper& g,
                                            const Eigen::Isometry3d& X_OG, int n,
                                            const Configuration& at, KinematicScratch* scratch) {
  if (model.obstacles().empty()) return std::nullopt;
  for (int k = 1; k < n; ++k) {
    PoseGripper(g, at(static_cast<double>(k) / n), scratch);
    if (auto r = CheckObstacles(model, scratch->shapes_G, X_OG)) return r;
  }
  return std::nullopt;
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
    // the scene's obstacles along the closing motion, every approach_step of pad travel
    const double travel = 0.5 * std::max(0.0, candidate.opening - candidate.width);
    const int n = std::max(2, static_cast<int>(std::ceil(travel / params.approach_step)));
    return CheckPathObstacles(
        model, g, X_OG, n,
        [&](double t) { return gripper::ActuatedAlongPath(g, s_open + t * (s_clear - s_open)); },
        &scratch);
  }

  // hands: touching fingers backed off by the clearance along their paths
  const Eigen::VectorXd q_a = HandClearJoints(g, candidate, params);
  PoseGripper(g, q_a, &scratch);
  if (auto r = CheckShapes(model, scratch.shapes_G, X_OG, params, Rejection::kCollisionGrasp)) {
    return r;
  }
  PoseGripper(g, g.q_open, &scratch);
  if (auto r = CheckApproach(model, X_OG, params, scratch.shapes_G)) return r;
  // the scene's obstacles along the straight joint path from open to the grasp
  return CheckPathObstacles(
      model, g, X_OG, kHandPathSamples,
      [&](double t) -> Eigen::VectorXd { return g.q_open + t * (q_a - g.q_open); }, &scratch);
}

}  // namespace grasp::planner
