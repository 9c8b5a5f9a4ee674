#include "validate/validate.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "evaluator/object_model.h"
#include "geometry/convex_hull.h"
#include "geometry/mass_properties.h"
#include "gripper/kinematic_gripper.h"
#include "validate/grasp_trials.h"
#include "validate/mujoco_model.h"
#include "validate/mjcf_scene.h"

namespace grasp::validate {
namespace {

constexpr double kConvexSlack = 0.99;  ///< volume / hull volume below this: not convex
/// Parts' hull volume / object volume outside [kPartsSlack, 1 / kPartsSlack]: a warning.
constexpr double kPartsSlack = 0.5;

}  // namespace

const char* ToString(SimStatus status) {
  switch (status) {
    case SimStatus::kOk:
      return "ok";
    case SimStatus::kNoGrasp:
      return "no_grasp";
    case SimStatus::kUnstable:
      return "unstable";
    case SimStatus::kNoPrediction:
      return "no_prediction";
    case SimStatus::kBlocked:
      return "blocked";
  }
  return "unknown";
}

void ValidateValidateParams(const ValidateParams& params) {
  ValidateFields(params);
  if (params.contact_time < 2.0 * params.timestep) {
    throw std::invalid_argument("contact_time " + FormatNumber(params.contact_time) +
                                ": must be at least twice the timestep (" +
                                FormatNumber(params.timestep) + " s)");
  }
}

TrialSteps EstimateTrialSteps(const ValidateParams& p, double grip_force, double hold_time) {
  // the close stops at settle_time; the hold lifts, then shakes six axes
  const double hold_seconds =
      2.0 * p.settle_time + p.lift_time + 6.0 * p.shake_cycles / p.shake_frequency;
  // a ramp to max_push grip forces (a couple's rate and limit scale alike), then the bisection
  const double push_seconds =
      p.max_push * grip_force / p.push_rate + p.push_bisections * (kPushRise + p.push_hold);
  TrialSteps steps;
  steps.hold = hold_seconds / p.timestep;
  steps.push = push_seconds / p.timestep;
  steps.held_push = (kPushRise + hold_time) / p.timestep;
  return steps;
}

namespace {

/// Refuses trials longer than kMaxTrialSteps, naming the options that set them.
void CheckTrialLength(const ValidateParams& p, double grip_force,
                      const std::vector<SimGrasp>& grasps) {
  double hold_time = 0.0;
  for (const SimGrasp& g : grasps) {
    for (const SimPush& push : g.pushes) hold_time = std::max(hold_time, push.hold_time);
  }
  const TrialSteps steps = EstimateTrialSteps(p, grip_force, hold_time);
  const auto refuse = [&](const std::string& trial, double count, const std::string& options) {
    const auto whole = [](double x) { return std::to_string(static_cast<long long>(x)); };
    throw std::invalid_argument(trial + " would take up to " + whole(std::ceil(count)) +
                                " steps of " + FormatNumber(p.timestep) + " s; at most " +
                                whole(kMaxTrialSteps) + ": " + options);
  };
  if (steps.hold > kMaxTrialSteps) {
    refuse("the close, settle and hold trial", steps.hold,
           "shorten --settle-time, --lift-time or --shake-cycles, or raise --shake-frequency or "
           "--timestep");
  }
  if (steps.push > kMaxTrialSteps) {
    refuse("a push (to --max-push " + FormatNumber(p.max_push) + " x " + FormatNumber(grip_force) +
               " N at --push-rate " + FormatNumber(p.push_rate) + " N/s, then --push-bisections)",
           steps.push,
           "raise --push-rate or --timestep, or lower --max-push, --push-bisections or "
           "--push-hold");
  }
  if (steps.held_push > kMaxTrialSteps) {
    refuse("a held push", steps.held_push, "hold it shorter, or raise --timestep");
  }
}

}  // namespace

SimGrasp SimGraspFromPlanned(const planner::PlannedGrasp& grasp,
                             const geometry::TriangleMesh& mesh) {
  const planner::GraspCandidate& c = grasp.candidate;
  SimGrasp s;
  s.rank = grasp.rank;
  s.X_OG = c.X_OG;
  s.opening = c.opening;
  s.p_GTips = c.p_GTips;
  s.q = c.q;
  s.q_open = c.q_open;
  s.contacts = c.contacts;
  s.contact_links = c.contact_links;
  s.min_radius = grasp.metrics.min_radius_exact;
  s.epsilon = grasp.metrics.epsilon;
  s.volume = grasp.metrics.volume;
  const int vertex = grasp.metrics.worst_vertex;
  s.has_worst =
      vertex >= 0 && vertex < mesh.num_vertices() && grasp.metrics.worst_direction.norm() > 0.0;
  if (s.has_worst) {
    s.worst_direction = grasp.metrics.worst_direction.normalized();
    s.p_OWorst = mesh.vertices.row(vertex).transpose();
  }
  return s;
}

std::optional<double> SpearmanCorrelation(const std::vector<double>& x,
                                          const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n) return std::nullopt;
  // average ranks, ties sharing the mean of their positions
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j + 1 < n && v[order[j + 1]] == v[order[i]]) ++j;
      for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * (i + j);
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / n;
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return std::nullopt;
  return sxy / std::sqrt(sxx * syy);
}

namespace {

/// Checks that each grasp carries what `gripper` needs: a URDF gripper's joint vectors (and a
/// URDF hand's contact links), a built-in hand's fingertips one per finger.
void CheckGrasps(const gripper::Gripper& gripper, const std::vector<SimGrasp>& grasps) {
  const bool hand = gripper.kind == gripper::GripperKind::kMultiFinger;
  for (const SimGrasp& g : grasps) {
    const int joints = gripper.kinematic ? gripper.kinematic->tree().num_joints() : 0;
    if (gripper.kinematic && (g.q.size() != joints || g.q_open.size() != joints)) {
      throw std::invalid_argument("grasp " + std::to_string(g.rank) +
                                  ": the URDF gripper needs its " + std::to_string(joints) +
                                  " joint values at the grasp and open");
    }
    if (gripper.kinematic && hand && g.contact_links.size() != g.contacts.size()) {
      throw std::invalid_argument("grasp " + std::to_string(g.rank) +
                                  ": the URDF hand needs the link of every contact");
    }
  }
  for (const SimGrasp& g : grasps) {
    if (hand && !gripper.kinematic && !g.p_GTips.empty() &&
        g.p_GTips.size() != gripper.hand.fingers.size()) {
      throw std::invalid_argument("grasp " + std::to_string(g.rank) + ": " +
                                  std::to_string(g.p_GTips.size()) + " fingertips for a hand of " +
                                  std::to_string(gripper.hand.fingers.size()) + " fingers");
    }
  }
}

/// The object's collision pieces in `scene`: its convex hull, or its parts' hulls (with a
/// warning when they do not make up its volume); `result` gets which, and the warnings.
void AddCollisionPieces(const SimObject& object, SceneInput* scene, ValidateResult* result) {
  if (object.parts.empty()) {
    result->collision = "convex_hull";
    const std::optional<geometry::ConvexHull3> hull =
        geometry::ComputeConvexHull(object.mesh.vertices);
    if (!hull || !(hull->volume > 0.0)) {
      throw std::invalid_argument("the object's convex hull is flat: it cannot be simulated");
    }
    Points3 points(hull->vertex_indices.size(), 3);
    for (std::size_t i = 0; i < hull->vertex_indices.size(); ++i) {
      points.row(i) = object.mesh.vertices.row(hull->vertex_indices[i]);
    }
    scene->parts.push_back(points);
    if (scene->inertia.volume < kConvexSlack * hull->volume) {
      result->warnings.push_back(
          "the object is not convex (" +
          FormatNumber(std::round(1000 * scene->inertia.volume / hull->volume) / 10) +
          " % of its convex hull): MuJoCo collides it as its hull; give --object-parts for a "
          "convex decomposition");
    }
  } else {
    result->collision = "parts";
    double parts_volume = 0.0;
    for (std::size_t k = 0; k < object.parts.size(); ++k) {
      const std::optional<geometry::ConvexHull3> hull =
          geometry::ComputeConvexHull(object.parts[k].vertices);
      if (!hull || !(hull->volume > 0.0)) {
        throw std::invalid_argument("object part " + std::to_string(k + 1) +
                                    " is flat (fewer than 4 non-coplanar points): not a convex "
                                    "piece");
      }
      Points3 points(hull->vertex_indices.size(), 3);
      for (std::size_t i = 0; i < hull->vertex_indices.size(); ++i) {
        points.row(i) = object.parts[k].vertices.row(hull->vertex_indices[i]);
      }
      scene->parts.push_back(points);
      parts_volume += hull->volume;
    }
    // pieces of another object, or in other units, would make a different object
    const double ratio = parts_volume / scene->inertia.volume;
    if (ratio < kPartsSlack || ratio > 1.0 / kPartsSlack) {
      result->warnings.push_back("the object parts' hulls hold " +
                                 FormatNumber(std::round(1000 * ratio) / 10) +
                                 " % of the object's volume: are they pieces of this object, in "
                                 "its units?");
    }
  }
}

/// The run's hold rate and each score's rank correlation with the breaking force.
void Summarize(const std::vector<SimGrasp>& grasps, ValidateResult* result) {
  std::vector<double> breaking, min_radius, epsilon, volume;
  int held = 0;
  for (std::size_t k = 0; k < result->validations.size(); ++k) {
    const GraspValidation& v = result->validations[k];
    const SimGrasp& g = grasps[result->indices[k]];
    held += v.hold_success ? 1 : 0;
    if (!v.breaking_force) continue;
    breaking.push_back(*v.breaking_force);
    min_radius.push_back(g.min_radius);
    epsilon.push_back(g.epsilon);
    volume.push_back(g.volume);
  }
  const std::size_t count = result->validations.size();
  result->hold_success_rate = count > 0 ? static_cast<double>(held) / count : 0.0;
  result->spearman_min_radius = SpearmanCorrelation(min_radius, breaking);
  result->spearman_epsilon = SpearmanCorrelation(epsilon, breaking);
  result->spearman_volume = SpearmanCorrelation(volume, breaking);
}

/// A scene's surroundings for the MuJoCo scene: each obstacle as the points of its convex hull,
/// the support, and the up direction.
void AddSurroundings(const SimScene& surroundings, SceneInput* scene, ValidateResult* result) {
  if (!(std::abs(surroundings.up_O.norm() - 1.0) < 1e-6)) {
    throw std::invalid_argument("validate: the scene's up direction is not a unit vector");
  }
  scene->up_O = surroundings.up_O;
  scene->support = surroundings.support;
  for (std::size_t k = 0; k < surroundings.obstacles.size(); ++k) {
    const geometry::TriangleMesh& obstacle = surroundings.obstacles[k];
    const std::optional<geometry::ConvexHull3> hull =
        geometry::ComputeConvexHull(obstacle.vertices);
    if (!hull || !(hull->volume > 0.0)) {
      throw std::invalid_argument("obstacle " + std::to_string(k + 1) +
                                  " is flat (fewer than 4 non-coplanar points): it cannot be "
                                  "simulated");
    }
    Points3 points(hull->vertex_indices.size(), 3);
    for (std::size_t i = 0; i < hull->vertex_indices.size(); ++i) {
      points.row(i) = obstacle.vertices.row(hull->vertex_indices[i]);
    }
    scene->obstacles.push_back(points);
    double volume = 0.0;
    try {
      volume = ComputeRigidInertia(obstacle, 1.0).volume;
    } catch (const std::invalid_argument&) {
      // an open or inside-out obstacle mesh: collided as its hull all the same
    }
    if (volume < kConvexSlack * hull->volume) {
      result->warnings.push_back("obstacle " + std::to_string(k + 1) +
                                 " is not convex: MuJoCo collides it as its convex hull");
    }
  }
}

}  // namespace

ValidateResult Validate(const ValidateRequest& request) {
  ValidateValidateParams(request.params);
  if (request.object == nullptr) throw std::invalid_argument("validate: no object");
  gripper::Gripper gripper = request.gripper;
  if (request.params.grip_force > 0.0) gripper.grip_force = request.params.grip_force;
  const bool hand = gripper.kind == gripper::GripperKind::kMultiFinger;
  CheckGrasps(gripper, request.grasps);
  if (!(gripper.grip_force > 0.0)) {
    throw std::invalid_argument("gripper '" + gripper.name() +
                                "' has no grip_force: give --grip-force N (the total grip "
                                "normal force) to simulate its squeeze");
  }
  CheckTrialLength(request.params, gripper.grip_force, request.grasps);
  InstallMujocoHandlers();
  ValidateResult result;
  result.grip_force = gripper.grip_force;

  // the scene common to every grasp: inertia and collision pieces
  SceneInput scene;
  scene.gripper = gripper;
  scene.params = request.params;

  const SimObject& object = *request.object;
  scene.inertia = ComputeRigidInertia(object.mesh, request.params.density, request.params.mass);
  result.mass = scene.inertia.mass;
  AddCollisionPieces(object, &scene, &result);
  AddSurroundings(request.scene, &scene, &result);

  // one model and data per grasp, each grasp on one thread
  const int n = static_cast<int>(request.grasps.size());
  result.validations.resize(n);
  std::vector<std::string> errors(n);
  std::vector<char> simulated(n, 0);
  std::atomic<int> done{0};
  const int threads = request.params.threads > 0 ? request.params.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    if (request.cancel != nullptr && request.cancel->load()) continue;
    try {
      SceneInput grasp_scene = scene;
      const SimGrasp& g = request.grasps[i];
      grasp_scene.X_OG = g.X_OG;
      grasp_scene.q = g.q;
      grasp_scene.q_open = g.q_open;
      grasp_scene.contacts = g.contacts;
      grasp_scene.contact_links = g.contact_links;
      grasp_scene.opening =
          g.opening > 0.0 ? std::min(g.opening, gripper.jaw.max_opening) : gripper.jaw.max_opening;
      // the grip force split evenly over the fingers that close
      int closing = 2;
      if (hand && gripper.kinematic) {
        closing = ClosingFingers(*gripper.kinematic, g.contact_links);
      } else if (hand) {
        closing = 0;
        for (std::size_t f = 0; f < gripper.hand.fingers.size(); ++f) {
          grasp_scene.p_GTips.push_back(g.p_GTips.empty() ? gripper.hand.fingers[f].p_GOpen
                                                          : g.p_GTips[f]);
          closing += FingerMoves(gripper.hand.fingers[f], grasp_scene.p_GTips[f]) ? 1 : 0;
        }
      }
      grasp_scene.squeeze = gripper.grip_force / std::max(closing, 1);
      result.validations[i] = SimulateGrasp(grasp_scene, g, gripper.grip_force);
      simulated[i] = 1;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    const int count = ++done;
    if (request.progress && omp_get_thread_num() == 0) request.progress(count, n);
  }
  for (const std::string& error : errors) {
    if (!error.empty()) throw std::runtime_error(error);
  }
  // a cancelled run keeps the grasps it finished
  std::vector<GraspValidation> finished;
  for (int i = 0; i < n; ++i) {
    if (!simulated[i]) continue;
    finished.push_back(std::move(result.validations[i]));
    result.indices.push_back(i);
  }
  result.validations = std::move(finished);
  result.cancelled = static_cast<int>(result.indices.size()) < n;
  if (request.progress && !result.cancelled) request.progress(n, n);

  Summarize(request.grasps, &result);
  return result;
}

}  // namespace grasp::validate
