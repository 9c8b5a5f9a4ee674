#include "planner/plan.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "evaluator/force_closure.h"
#include "evaluator/score_bound.h"
#include "planner/antipodal_sampler.h"
#include "planner/contact_set_sampler.h"
#include "planner/grasp_collision.h"
#include "planner/kinematic_sampler.h"
#include "planner/multi_finger_sampler.h"
#include "planner/random.h"
#include "planner/robust_score.h"

namespace grasp::planner {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// A ranked candidate.
struct Scored {
  double score = 0.0;
  GraspCandidate candidate;
};

/// Better first; ties by draw, then variant (deterministic).
bool Better(const Scored& a, const Scored& b) {
  if (a.score != b.score) return a.score > b.score;
  if (a.candidate.draw != b.candidate.draw) return a.candidate.draw < b.candidate.draw;
  return a.candidate.variant < b.candidate.variant;
}

/// Per-thread counters of the search.
struct ThreadStats {
  long candidates = 0, collision_free = 0, force_closure = 0, scored = 0, pruned = 0;
  RejectionCounts rejections{};
  double sampling = 0.0, collision = 0.0;
  std::vector<Scored> scored_candidates;
};

/// Step 1: the candidates the sampler proposes in one draw (its own random engine).
std::vector<GraspCandidate> Propose(const PlannerModel& model, const PlanParams& params, int draw,
                                    RejectionCounts* rejections) {
  std::mt19937_64 rng = DrawEngine(params.seed, static_cast<std::uint64_t>(draw));
  std::vector<GraspCandidate> candidates;
  const bool kinematic = model.gripper().gripper.kinematic != nullptr;
  switch (params.sampler) {
    case SamplerKind::kAntipodal:
      if (kinematic) {
        candidates = SampleKinematicJaw(model, params, rng, draw, rejections);
        break;
      }
      candidates =
          SampleAntipodal(model, params.antipodal, params.eval.friction.mu, rng, draw, rejections);
      break;
    case SamplerKind::kMultiFinger:
      if (kinematic) {
        if (auto c = SampleKinematicHand(model, params, rng, draw, rejections)) {
          candidates.push_back(std::move(*c));
        }
        break;
      }
      if (auto c =
              SampleHand(model, params.hand, params.collision.clearance, rng, draw, rejections)) {
        candidates.push_back(std::move(*c));
      }
      break;
    case SamplerKind::kContactSet:
      if (auto c = SampleContactSet(model, params.contact_set, rng, draw, rejections)) {
        candidates.push_back(std::move(*c));
      }
      break;
    case SamplerKind::kAuto:
      break;  // resolved before the search
  }
  return candidates;
}

/// The pruning bar: the worst score of `top` scored candidates pairwise at least twice
/// duplicate_distance apart (-inf until there are that many). Sound because PoseDistance is a
/// metric: a grasp within duplicate_distance of two of them would put them closer than twice
/// that, so the greedy selection keeps, for each of them, itself or a better grasp, all
/// distinct: `top` grasps better than any candidate scoring below the bar, which is therefore
/// never kept. Replacements only raise the bar.
class PruningBar {
 public:
  explicit PruningBar(const PlanParams& params) : params_(params) {}

  /// The bar (read without the lock).
  double value() const { return bar_.load(std::memory_order_relaxed); }

  /// Offers a scored candidate (thread-safe).
  void Offer(double score, const Eigen::Isometry3d& X_OG) {
    if (params_.top <= 0 || !(score > value())) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    // members closer than the separation conflict with the new one
    const double separation = 2.0 * params_.duplicate_distance * (1.0 + 1e-9) + 1e-12;
    int conflict = -1, conflicts = 0;
    for (int i = 0; i < static_cast<int>(members_.size()); ++i) {
      if (PoseDistance(members_[i].X_OG, X_OG, params_.distance) < separation) {
        conflict = i;
        ++conflicts;
      }
    }
    if (conflicts > 1) return;
    if (conflicts == 1) {
      // a better one in place of the one it conflicts with
      if (!(score > members_[conflict].score)) return;
      members_[conflict] = Member{score, X_OG};
    } else if (static_cast<int>(members_.size()) < params_.top) {
      members_.push_back(Member{score, X_OG});
    } else {
      // in place of the worst
      auto worst =
          std::min_element(members_.begin(), members_.end(),
                           [](const Member& a, const Member& b) { return a.score < b.score; });
      if (!(score > worst->score)) return;
      *worst = Member{score, X_OG};
    }
    if (static_cast<int>(members_.size()) == params_.top) {
      double bar = members_[0].score;
      for (const Member& m : members_) bar = std::min(bar, m.score);
      bar_.store(bar, std::memory_order_relaxed);
    }
  }

 private:
  struct Member {
    double score;
    Eigen::Isometry3d X_OG;
  };
  const PlanParams& params_;
  std::mutex mutex_;
  std::vector<Member> members_;
  std::atomic<double> bar_{-std::numeric_limits<double>::infinity()};
};

/// What the score bounds need of the object, built once per plan.
struct BoundProbes {
  evaluator::RadiusProbes radius;  ///< min_radius
  evaluator::VolumeProbes volume;  ///< volume before the hull (none when unrestricted)
  /// volume after the hull: S over a few points per direction (evaluator::BuildProbeCache)
  evaluator::DirectionCache volume_cache;
};

/// An upper bound on the score of a candidate with these primitive wrenches (inf when the
/// score has none: the exact volume of an unrestricted set).
double ScoreUpperBound(ScoreKind score, const BoundProbes& probes, const Wrenches& wrenches,
                       const evaluator::EvalParams& eval, double torque_scale) {
  switch (score) {
    case ScoreKind::kMinRadius:
      return evaluator::MinRadiusUpperBound(probes.radius, wrenches, eval.total_offset_wrench());
    case ScoreKind::kEpsilon:
      return evaluator::EpsilonUpperBound(wrenches, torque_scale);
    case ScoreKind::kVolume:
      return evaluator::VolumeUpperBound(probes.volume, wrenches, eval.total_offset_wrench());
  }
  return std::numeric_limits<double>::infinity();
}

/// What ranking one collision-free candidate gave: its score, or why it was turned down.
struct RankOutcome {
  bool pruned = false;  ///< its score bound was below the bar: not evaluated
  bool force_closure = false;
  std::optional<Rejection> rejection;
  double score = 0.0;
};

/// Step 3: a cheap necessary force-closure test on the candidate's wrenches, then the
/// evaluator on the same wrenches with only what the score needs.
/// A candidate that passes the cheap force-closure test but whose score bound (with a relative
/// margin for rounding) is below `bar` is pruned before the hull.
RankOutcome Rank(const evaluator::ObjectModel& object, const evaluator::DisturbanceSet& set,
                 evaluator::EvalWorkspace& workspace, const GraspCandidate& candidate,
                 const evaluator::EvalParams& rank_params, ScoreKind score,
                 const geometry::DirectionSet* directions, const evaluator::DirectionCache* cache,
                 const BoundProbes* probes, double bar) {
  RankOutcome outcome;
  const auto start = Clock::now();
  const Wrenches wrenches =
      evaluator::ComputePrimitiveWrenches(candidate.contacts, rank_params.friction, object.p_OR);
  const bool maybe = evaluator::MayBeForceClosure(wrenches);
  if (!maybe) {
    workspace.timings.hull += SecondsSince(start);
    outcome.rejection = Rejection::kNotForceClosure;
    return outcome;
  }
  if (probes != nullptr && bar > 0.0) {
    const double torque_scale = object.r_max > 0.0 ? 1.0 / object.r_max : 1.0;
    const double bound = ScoreUpperBound(score, *probes, wrenches, rank_params, torque_scale);
    if (bound * (1.0 + 1e-9) < bar) {
      workspace.timings.hull += SecondsSince(start);
      outcome.pruned = true;
      return outcome;
    }
  }
  workspace.timings.hull += SecondsSince(start);
  evaluator::EvalRequest request;
  request.contacts = candidate.contacts;
  request.directions = directions;
  request.wrenches = &wrenches;
  request.direction_cache = cache;
  request.params = rank_params;
  if (probes != nullptr && score == ScoreKind::kVolume && bar > 0.0) {
    request.volume_probes = &probes->volume_cache;
    request.volume_cutoff = bar;
  }
  const evaluator::EvalResult r = evaluator::Evaluate(object, set, workspace, request);
  if (r.below_cutoff) {
    outcome.pruned = true;
    return outcome;
  }
  if (r.status == evaluator::EvalStatus::kHullFailed) {
    outcome.rejection = Rejection::kEvaluationFailed;
  } else if (!r.force_closure) {
    outcome.rejection = Rejection::kNotForceClosure;
  } else if (r.status == evaluator::EvalStatus::kOffsetNotResistible) {
    outcome.force_closure = true;
    outcome.rejection = Rejection::kOffsetNotResistible;
  } else {
    outcome.force_closure = true;
    outcome.score = ScoreOf(r, score);
    if (std::isnan(outcome.score)) outcome.rejection = Rejection::kEvaluationFailed;
  }
  return outcome;
}

/// Step 4: the best candidates (a strict total order: draws and variants are unique), each
/// closer than duplicate_distance to a better one merged into it, at most `top`.
std::vector<const Scored*> SelectDistinct(std::vector<Scored>* all, const PlanParams& params,
                                          long* duplicates) {
  std::sort(all->begin(), all->end(), Better);
  std::vector<const Scored*> kept;
  for (const Scored& s : *all) {
    if (static_cast<int>(kept.size()) >= params.top) break;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const Scored* k) {
      return PoseDistance(k->candidate.X_OG, s.candidate.X_OG, params.distance) <
             params.duplicate_distance;
    });
    if (duplicate) {
      ++*duplicates;
      continue;
    }
    kept.push_back(&s);
  }
  return kept;
}

/// Step 5: the kept grasps evaluated in full, in parallel.
std::vector<PlannedGrasp> EvaluateKept(const evaluator::ObjectModel& object,
                                       const evaluator::DisturbanceSet& set,
                                       const std::vector<const Scored*>& kept,
                                       const PlanParams& params,
                                       const geometry::DirectionSet* directions,
                                       const evaluator::DirectionCache* cache, int threads,
                                       const std::atomic<bool>* cancel) {
  std::vector<PlannedGrasp> grasps(kept.size());
  evaluator::EvalParams full = params.eval;
  full.compute_surface = full.compute_exact = full.compute_volume = full.compute_gws_volume = true;
#pragma omp parallel num_threads(threads)
  {
    evaluator::EvalWorkspace workspace;
#pragma omp for schedule(dynamic)
    for (int i = 0; i < static_cast<int>(kept.size()); ++i) {
      if (cancel != nullptr && cancel->load()) continue;
      PlannedGrasp& grasp = grasps[i];
      grasp.rank = i;
      grasp.score = kept[i]->score;
      grasp.candidate = kept[i]->candidate;
      evaluator::EvalRequest request;
      request.contacts = grasp.candidate.contacts;
      request.directions = directions;
      request.direction_cache = cache;
      request.params = full;
      grasp.metrics = evaluator::Evaluate(object, set, workspace, request);
    }
  }
  return grasps;
}

/// Step 6 (optional): the kept grasps' robust scores, in parallel.
void ScoreRobustly(const PlannerModel& model, const PlanParams& params,
                   const evaluator::DisturbanceSet& set, const geometry::DirectionSet* directions,
                   const evaluator::DirectionCache* cache, int threads,
                   const std::atomic<bool>* cancel, std::vector<PlannedGrasp>* grasps) {
  RobustRequest request;
  request.params = &params;
  request.set = &set;
  request.directions = directions;
  request.cache = cache;
#pragma omp parallel num_threads(threads)
  {
    evaluator::EvalWorkspace workspace;
#pragma omp for schedule(dynamic)
    for (int i = 0; i < static_cast<int>(grasps->size()); ++i) {
      if (cancel != nullptr && cancel->load()) continue;
      PlannedGrasp& grasp = (*grasps)[i];
      grasp.robust = ComputeRobustScores(model, request, grasp.candidate, workspace);
    }
  }
}

/// Steps 4 to 6: the best distinct candidates of `all`, evaluated in full (and scored
/// robustly when asked); none when cancelled. Builds the direction cache when the search did
/// not and S is computed the fast way.
std::vector<PlannedGrasp> EvaluateBest(const PlannerModel& model,
                                       const evaluator::DisturbanceSet& set,
                                       std::vector<Scored>* all, const PlanParams& params,
                                       const geometry::DirectionSet* directions, bool fast_surface,
                                       int threads, const std::atomic<bool>* cancel,
                                       evaluator::DirectionCache* cache, long* duplicates) {
  const std::vector<const Scored*> kept = SelectDistinct(all, params, duplicates);
  if (cancel != nullptr && cancel->load()) return {};
  if (cache->empty() && kept.size() > 1 && fast_surface &&
      !evaluator::SurfaceUsesTree(set, params.eval.surface)) {
    *cache = evaluator::BuildDirectionCache(set, directions->directions);
  }
  std::vector<PlannedGrasp> grasps =
      EvaluateKept(model.object(), set, kept, params, directions, cache, threads, cancel);
  if (params.robust.samples > 0) {
    ScoreRobustly(model, params, set, directions, cache, threads, cancel, &grasps);
  }
  return grasps;
}

/// The evaluator params of ranking: only what the score needs.
evaluator::EvalParams RankParams(const PlanParams& params, const evaluator::DisturbanceSet& set) {
  evaluator::EvalParams rank_params = params.eval;
  rank_params.compute_exact = params.score == ScoreKind::kMinRadius;
  rank_params.compute_volume = params.score == ScoreKind::kVolume;
  rank_params.compute_surface = params.score == ScoreKind::kVolume && !set.unrestricted;
  rank_params.compute_gws_volume = false;
  return rank_params;
}

/// The probes of the score's upper bound (pruning).
BoundProbes BuildBoundProbes(const PlanParams& params, const evaluator::DisturbanceSet& set,
                             const geometry::DirectionSet& directions) {
  BoundProbes probes;
  if (params.score == ScoreKind::kMinRadius) probes.radius = evaluator::BuildRadiusProbes(set);
  if (params.score == ScoreKind::kVolume && !set.unrestricted) {
    probes.volume = evaluator::BuildVolumeProbes(set, directions);
    probes.volume_cache = evaluator::BuildProbeCache(set, directions.directions);
  }
  return probes;
}

/// The request's directions, else those of params.eval.directions, built into `built`.
/// @throws std::invalid_argument if the set is empty.
const geometry::DirectionSet* DirectionsOf(const PlanRequest& request, const PlanParams& params,
                                           std::optional<geometry::DirectionSet>* built) {
  const geometry::DirectionSet* directions = request.directions;
  if (directions == nullptr) {
    directions = &built->emplace(geometry::BuildDirectionSet(params.eval.directions));
  }
  if (directions->size() == 0) throw std::invalid_argument("directions: the set is empty");
  return directions;
}

/// Progress (called from the first thread after its draw `count`), at most ten times a second
/// and not for the last draw (Plan reports that once the search is done).
void ReportProgress(const PlanRequest& request, long count, int samples,
                    Clock::time_point* last_progress) {
  if (request.progress && SecondsSince(*last_progress) > 0.1 && count < samples) {
    *last_progress = Clock::now();
    request.progress(count, samples);
  }
}

/// Adds a thread's counts, timings and scored candidates (moved) to the plan's.
/// @pre the caller holds the plan's merge lock.
void MergeThreadStats(ThreadStats* local, const evaluator::EvalWorkspace& workspace,
                      PlanStats* stats, std::vector<Scored>* all) {
  stats->candidates += local->candidates;
  stats->collision_free += local->collision_free;
  stats->force_closure += local->force_closure;
  stats->scored += local->scored;
  stats->pruned += local->pruned;
  for (int i = 0; i < kNumRejections; ++i) stats->rejections[i] += local->rejections[i];
  stats->sampling_seconds += local->sampling;
  stats->collision_seconds += local->collision;
  stats->hull_seconds += workspace.timings.hull;
  stats->score_seconds += workspace.timings.scores;
  for (Scored& scored : local->scored_candidates) all->push_back(std::move(scored));
}

}  // namespace

double ScoreOf(const evaluator::EvalResult& result, ScoreKind kind) {
  switch (kind) {
    case ScoreKind::kMinRadius:
      return result.min_radius_exact;
    case ScoreKind::kVolume:
      return result.volume;
    case ScoreKind::kEpsilon:
      return result.epsilon;
  }
  return 0.0;
}

PlanResult Plan(const PlannerModel& model, const PlanRequest& request) {
  const auto start = Clock::now();
  ValidatePlanParams(request.params);
  PlanParams params = ResolvePlanParams(request.params, model.gripper().gripper);
  // the object's weight joins the offset the grasp must resist
  params.eval.gravity += WeightOffset(params.mass, model.gripper().gripper);
  const evaluator::ObjectModel& object = model.object();
  const evaluator::DisturbanceSet set =
      evaluator::BuildDisturbanceSet(object, params.eval.disturbance);
  std::optional<geometry::DirectionSet> built;
  const geometry::DirectionSet* directions = DirectionsOf(request, params, &built);

  const evaluator::EvalParams rank_params = RankParams(params, set);
  // pruning: the score's bound, and the bar it must reach
  const bool prune = request.prune;
  const BoundProbes probes = prune ? BuildBoundProbes(params, set, *directions) : BoundProbes{};
  PruningBar bar(params);
  // what S needs of the object alone (the same results): for the search when the score needs
  // S, else built for the kept grasps
  const bool fast_surface = params.eval.surface.algorithm == evaluator::SurfaceAlgorithm::kFast;
  evaluator::DirectionCache cache;
  if (rank_params.compute_surface && fast_surface &&
      !evaluator::SurfaceUsesTree(set, params.eval.surface)) {
    cache = evaluator::BuildDirectionCache(set, directions->directions);
  }

  PlanResult result;
  PlanStats& stats = result.stats;
  std::vector<Scored> all;  // the order threads add to it does not matter: sorted below
  std::atomic<long> done{0};
  std::atomic<bool> found{false};
  const int threads = params.threads > 0 ? params.threads : omp_get_max_threads();
  auto last_progress = Clock::now();
  // guards stats and `all` within this plan (not OpenMP's named criticals: those are one lock
  // for every plan of the process, and db build runs plans on several threads at once)
  std::mutex merge_mutex;

  // the search: propose, collide, rank
#pragma omp parallel num_threads(threads)
  {
    evaluator::EvalWorkspace workspace;
    ThreadStats local;
#pragma omp for schedule(dynamic, 4) nowait
    for (int draw = 0; draw < params.samples; ++draw) {
      // a cancelled run skips the remaining draws
      if (request.cancel != nullptr && request.cancel->load()) continue;
      auto t0 = Clock::now();
      std::vector<GraspCandidate> candidates = Propose(model, params, draw, &local.rejections);
      local.sampling += SecondsSince(t0);

      for (GraspCandidate& candidate : candidates) {
        if (request.cancel != nullptr && request.cancel->load()) break;
        ++local.candidates;
        auto reject = [&](Rejection r) { ++local.rejections[static_cast<int>(r)]; };

        // step 2: collision (none for contact sets: there is no gripper)
        t0 = Clock::now();
        const std::optional<Rejection> collision =
            params.sampler == SamplerKind::kContactSet
                ? std::nullopt
                : CheckCollision(model, candidate, params.collision);
        local.collision += SecondsSince(t0);
        if (collision) {
          reject(*collision);
          continue;
        }
        ++local.collision_free;

        const RankOutcome outcome =
            Rank(object, set, workspace, candidate, rank_params, params.score, directions, &cache,
                 prune ? &probes : nullptr, bar.value());
        if (outcome.pruned) {
          ++local.pruned;
          continue;
        }
        if (outcome.force_closure) {
          ++local.force_closure;
          if (!found.exchange(true)) {
            const std::lock_guard<std::mutex> lock(merge_mutex);
            stats.first_force_closure_seconds = SecondsSince(start);
          }
        }
        if (outcome.rejection) {
          reject(*outcome.rejection);
          continue;
        }
        ++local.scored;
        if (prune) bar.Offer(outcome.score, candidate.X_OG);
        local.scored_candidates.push_back(Scored{outcome.score, std::move(candidate)});
      }

      // progress from the first thread
      const long count = ++done;
      if (omp_get_thread_num() == 0) ReportProgress(request, count, params.samples, &last_progress);
    }
    {
      const std::lock_guard<std::mutex> lock(merge_mutex);
      MergeThreadStats(&local, workspace, &stats, &all);
    }
  }
  stats.draws = params.samples;
  stats.search_seconds = SecondsSince(start);
  if (request.progress) request.progress(params.samples, params.samples);

  // the best distinct candidates, evaluated in full
  auto cancelled = [&] { return request.cancel != nullptr && request.cancel->load(); };
  const auto final_start = Clock::now();
  result.grasps = EvaluateBest(model, set, &all, params, directions, fast_surface, threads,
                               request.cancel, &cache, &stats.duplicates);
  stats.final_seconds = SecondsSince(final_start);
  stats.seconds = SecondsSince(start);
  result.cancelled = cancelled();
  if (result.cancelled) result.grasps.clear();
  return result;
}

}  // namespace grasp::planner
