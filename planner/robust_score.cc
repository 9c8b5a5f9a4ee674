#include "planner/robust_score.h"

#include <algorithm>
#include <cmath>

#include "common/assert.h"
#include "planner/antipodal_sampler.h"
#include "planner/kinematic_sampler.h"
#include "planner/multi_finger_sampler.h"
#include "planner/plan.h"
#include "planner/plan_params.h"
#include "planner/random.h"

namespace grasp::planner {
namespace {

/// Salt of the robust engines, so that they never repeat a sampler draw's stream.
constexpr std::uint64_t kRobustSalt = 0x5EED0F0B0B05ull;

/// A contact set's contacts carried by the rigid motion X_new_old and found again on the
/// surface: a ray along each moved inward normal from `reach` outside the moved point.
std::optional<GraspCandidate> MoveContactSet(const PlannerModel& model,
                                             const GraspCandidate& nominal,
                                             const Eigen::Isometry3d& X_OG, double reach) {
  const Eigen::Isometry3d X_moved = X_OG * nominal.X_OG.inverse();  // in O, old to new
  GraspCandidate moved = nominal;
  moved.X_OG = X_OG;
  for (evaluator::Contact& c : moved.contacts) {
    const Eigen::Vector3d p_O = X_moved * c.p_OC;
    const Eigen::Vector3d n_O = (X_moved.linear() * c.n_C).normalized();
    const auto hit = model.rays().Cast(p_O - reach * n_O, n_O, 2.0 * reach);
    if (!hit) return std::nullopt;
    c.p_OC = hit->p_OH;
    c.n_C = hit->n_O.dot(n_O) > 0.0 ? hit->n_O : Eigen::Vector3d(-hit->n_O);
    if (!c.t_C.isZero()) c.t_C = X_moved.linear() * c.t_C;
  }
  return moved;
}

}  // namespace

double Quantile(std::vector<double> values, double q) {
  GRASP_ASSERT(!values.empty() && q >= 0.0 && q <= 1.0);
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

std::optional<GraspCandidate> RecloseAt(const PlannerModel& model, const PlanParams& params,
                                        const GraspCandidate& nominal,
                                        const Eigen::Isometry3d& X_OG) {
  const gripper::GripperModel& gripper = model.gripper();
  const bool kinematic = gripper.gripper.kinematic != nullptr;
  switch (params.sampler) {
    case SamplerKind::kAntipodal: {
      if (!kinematic) {
        return ClosePads(model, params.antipodal, params.eval.friction.mu, X_OG, nominal.opening)
            .candidate;
      }
      const gripper::KinematicGripper& g = *gripper.gripper.kinematic;
      KinematicScratch scratch;
      const double s_open = gripper::SolvePadGap(g, nominal.opening, &scratch.fk);
      const double s_guess = gripper::SolvePadGap(g, nominal.width, &scratch.fk);
      return CloseKinematicPads(model, params, X_OG, s_open, s_guess, &scratch).candidate;
    }
    case SamplerKind::kMultiFinger: {
      if (!kinematic) {
        return CloseFingers(model, params.hand, params.collision.clearance, X_OG).candidate;
      }
      KinematicScratch scratch;
      return CloseKinematicFingers(model, params, X_OG, &scratch).candidate;
    }
    case SamplerKind::kContactSet: {
      const double reach = 3.0 * params.robust.sigma_translation +
                           params.robust.sigma_rotation * model.object().r_max + 0.002;
      return MoveContactSet(model, nominal, X_OG, reach);
    }
    case SamplerKind::kAuto:
      break;
  }
  GRASP_ASSERT(false && "RecloseAt: unresolved sampler");
  return std::nullopt;
}

RobustScores ComputeRobustScores(const PlannerModel& model, const RobustRequest& request,
                                 const GraspCandidate& grasp, evaluator::EvalWorkspace& workspace) {
  const PlanParams& params = *request.params;
  const RobustParams& robust = params.robust;
  GRASP_ASSERT(robust.samples > 0);
  // one stream per grasp, from what identifies it in the search
  std::mt19937_64 rng =
      DrawEngine(params.seed ^ kRobustSalt, (static_cast<std::uint64_t>(grasp.draw) << 8) ^
                                                static_cast<std::uint64_t>(grasp.variant));
  // one copy per grasp whose friction each sample draws: the closing and the evaluation use it
  PlanParams drawn = params;
  evaluator::EvalParams& eval = drawn.eval;
  eval.compute_exact = true;
  eval.compute_surface = eval.compute_volume = eval.compute_gws_volume = false;

  RobustScores out;
  out.samples = robust.samples;
  std::vector<double> radii, epsilons;
  for (int s = 0; s < robust.samples; ++s) {
    // the draws, in a fixed order: shift, turn (in G), friction
    Eigen::Vector3d t_G, w_G;
    for (int i = 0; i < 3; ++i) t_G(i) = robust.sigma_translation * Normal01(rng);
    for (int i = 0; i < 3; ++i) w_G(i) = robust.sigma_rotation * Normal01(rng);
    eval.friction.mu = std::max(0.0, params.eval.friction.mu + robust.sigma_mu * Normal01(rng));
    Eigen::Isometry3d X_GGp = Eigen::Isometry3d::Identity();  // the perturbed G in G
    if (w_G.norm() > 0.0) X_GGp.linear() = Eigen::AngleAxisd(w_G.norm(), w_G.normalized()).matrix();
    X_GGp.translation() = t_G;
    double radius = 0.0, epsilon = 0.0;
    if (const auto moved = RecloseAt(model, drawn, grasp, grasp.X_OG * X_GGp)) {
      ++out.touched;
      evaluator::EvalRequest eval_request;
      eval_request.contacts = moved->contacts;
      eval_request.directions = request.directions;
      eval_request.direction_cache =
          request.cache != nullptr && !request.cache->empty() ? request.cache : nullptr;
      eval_request.params = eval;
      const evaluator::EvalResult r =
          evaluator::Evaluate(model.object(), *request.set, workspace, eval_request);
      if (r.force_closure && r.status == evaluator::EvalStatus::kOk) {
        ++out.force_closure;
        radius = std::isfinite(r.min_radius_exact) ? r.min_radius_exact : 0.0;
        epsilon = std::isfinite(r.epsilon) ? r.epsilon : 0.0;
      }
    }
    radii.push_back(radius);
    epsilons.push_back(epsilon);
  }
  out.min_radius = Quantile(radii, robust.quantile);
  out.epsilon = Quantile(epsilons, robust.quantile);
  for (int s = 0; s < robust.samples; ++s) {
    out.min_radius_mean += radii[s] / robust.samples;
    out.epsilon_mean += epsilons[s] / robust.samples;
  }
  return out;
}

}  // namespace grasp::planner
