#include "planner/pose_grasps.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "common/assert.h"
#include "planner/antipodal_sampler.h"
#include "planner/grasp_collision.h"
#include "planner/kinematic_sampler.h"
#include "planner/multi_finger_sampler.h"
#include "planner/robust_score.h"

namespace grasp::planner {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The evaluator's verdict on an evaluated grasp (nullopt: scored).
std::optional<Rejection> VerdictOf(const evaluator::EvalResult& r, double score) {
  if (r.status == evaluator::EvalStatus::kHullFailed) return Rejection::kEvaluationFailed;
  if (!r.force_closure) return Rejection::kNotForceClosure;
  if (r.status == evaluator::EvalStatus::kOffsetNotResistible) {
    return Rejection::kOffsetNotResistible;
  }
  if (std::isnan(score)) return Rejection::kEvaluationFailed;
  return std::nullopt;
}

/// One pose: closed, collision-checked and, when free, evaluated in full.
PoseGrasp ScorePose(const PlannerModel& model, const PlanParams& params,
                    const evaluator::DisturbanceSet& set, const geometry::DirectionSet* directions,
                    const evaluator::DirectionCache* cache, const Eigen::Isometry3d& X_OG,
                    int index, evaluator::EvalWorkspace& workspace) {
  PoseGrasp out;
  out.grasp.rank = index;
  out.grasp.candidate.X_OG = X_OG;
  out.grasp.candidate.draw = index;
  PoseClosing closing = CloseAtPose(model, params, X_OG);
  if (!closing.candidate) {
    out.rejection = closing.reason;
    return out;
  }
  GraspCandidate& candidate = *closing.candidate;
  candidate.draw = index;
  candidate.variant = 0;
  out.grasp.candidate = candidate;
  if (const std::optional<Rejection> collision =
          CheckCollision(model, candidate, params.collision)) {
    out.rejection = *collision;
    return out;
  }
  evaluator::EvalRequest request;
  request.contacts = candidate.contacts;
  request.directions = directions;
  request.direction_cache = cache != nullptr && !cache->empty() ? cache : nullptr;
  request.params = params.eval;
  request.params.compute_surface = request.params.compute_exact = true;
  request.params.compute_volume = request.params.compute_gws_volume = true;
  out.grasp.metrics = evaluator::Evaluate(model.object(), set, workspace, request);
  out.grasp.score = ScoreOf(out.grasp.metrics, params.score);
  out.rejection = VerdictOf(out.grasp.metrics, out.grasp.score);
  if (out.rejection) out.grasp.score = 0.0;
  return out;
}

}  // namespace

PoseClosing CloseAtPose(const PlannerModel& model, const PlanParams& params,
                        const Eigen::Isometry3d& X_OG) {
  const gripper::Gripper& gripper = model.gripper().gripper;
  PoseClosing out;
  auto take = [&](std::optional<GraspCandidate> candidate, Rejection reason) {
    out.candidate = std::move(candidate);
    out.reason = reason;
    if (out.candidate) {
      out.candidate->draw = -1;
      if (gripper.kinematic) {
        out.candidate->X_OGPregrasp = out.candidate->X_OG;
        out.candidate->X_OGPregrasp.translation() -=
            params.collision.standoff * out.candidate->X_OG.linear().col(2);
      }
    }
  };
  switch (params.sampler) {
    case SamplerKind::kAntipodal: {
      if (!gripper.kinematic) {
        // 0: from the maximum opening
        PadClosing c = ClosePads(model, params.antipodal, params.eval.friction.mu, X_OG, 0.0);
        take(std::move(c.candidate), c.reason);
        break;
      }
      const gripper::KinematicGripper& g = *gripper.kinematic;
      KinematicScratch scratch;
      const double s_open = gripper::SolvePadGap(g, g.max_span, &scratch.fk);
      KinematicClosing c = CloseKinematicPads(model, params, X_OG, s_open, s_open, &scratch);
      take(std::move(c.candidate), c.reason);
      break;
    }
    case SamplerKind::kMultiFinger: {
      if (!gripper.kinematic) {
        FingerClosing c = CloseFingers(model, params.hand, params.collision.clearance, X_OG);
        take(std::move(c.candidate), c.reason);
        break;
      }
      KinematicScratch scratch;
      KinematicClosing c = CloseKinematicFingers(model, params, X_OG, &scratch);
      take(std::move(c.candidate), c.reason);
      break;
    }
    case SamplerKind::kContactSet:
    case SamplerKind::kAuto:
      GRASP_ASSERT(false && "CloseAtPose: a gripper's sampler, resolved");
      break;
  }
  return out;
}

PoseResult EvaluatePoses(const PlannerModel& model, const PoseRequest& request) {
  const auto start = Clock::now();
  ValidatePlanParams(request.params);
  PlanParams params = ResolvePlanParams(request.params, model.gripper().gripper);
  if (params.sampler == SamplerKind::kContactSet) {
    throw std::invalid_argument(
        "sampler: contact_set places no gripper; poses need a gripper's sampler (antipodal or "
        "multi_finger)");
  }
  params.eval.gravity += WeightOffset(params.mass, model.gripper().gripper);
  const evaluator::DisturbanceSet set =
      evaluator::BuildDisturbanceSet(model.object(), params.eval.disturbance);
  std::optional<geometry::DirectionSet> built;
  const geometry::DirectionSet* directions = request.directions;
  if (directions == nullptr) {
    directions = &built.emplace(geometry::BuildDirectionSet(params.eval.directions));
  }
  if (directions->size() == 0) throw std::invalid_argument("directions: the set is empty");
  const int count = static_cast<int>(request.X_OG.size());
  evaluator::DirectionCache cache;
  if (count > 1 && params.eval.surface.algorithm == evaluator::SurfaceAlgorithm::kFast &&
      !evaluator::SurfaceUsesTree(set, params.eval.surface)) {
    cache = evaluator::BuildDirectionCache(set, directions->directions);
  }
  RobustRequest robust;
  robust.params = &params;
  robust.set = &set;
  robust.directions = directions;
  robust.cache = &cache;

  PoseResult result;
  result.grasps.resize(count);
  const int threads = params.threads > 0 ? params.threads : omp_get_max_threads();
  auto cancelled = [&] { return request.cancel != nullptr && request.cancel->load(); };
#pragma omp parallel num_threads(threads)
  {
    evaluator::EvalWorkspace workspace;
#pragma omp for schedule(dynamic)
    for (int i = 0; i < count; ++i) {
      if (cancelled()) continue;
      PoseGrasp& g = result.grasps[i];
      g = ScorePose(model, params, set, directions, &cache, request.X_OG[i], i, workspace);
      if (params.robust.samples > 0 && g.evaluated()) {
        g.grasp.robust = ComputeRobustScores(model, robust, g.grasp.candidate, workspace);
      }
    }
  }

  // the counters of a plan, for the same document
  PlanStats& stats = result.stats;
  stats.draws = stats.candidates = count;
  for (const PoseGrasp& g : result.grasps) {
    if (g.evaluated()) ++stats.collision_free;
    if (g.evaluated() && g.grasp.metrics.force_closure) ++stats.force_closure;
    if (!g.rejection) ++stats.scored;
    if (g.rejection) ++stats.rejections[static_cast<int>(*g.rejection)];
  }
  stats.seconds = stats.final_seconds = SecondsSince(start);
  result.cancelled = cancelled();
  return result;
}

}  // namespace grasp::planner
