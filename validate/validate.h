#pragma once
/// @file
/// Physics validation of planned grasps in MuJoCo: per grasp, close and settle without
/// gravity, a hold trial (lift and shake under gravity) and a disturbance trial (a push ramped
/// from 0 at the evaluator's worst vertex along its worst direction until the object slips).
/// MuJoCo stays inside the .cc files (README.md, "Physics validation").

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "evaluator/contact.h"
#include "geometry/mesh.h"
#include "gripper/collision.h"
#include "gripper/gripper.h"
#include "planner/plan.h"
#include "validate/validate_params.h"

namespace grasp::validate {

/// The grasped object, in its frame O (meters). World = O at the start of every trial, with
/// gravity along -z of O.
struct SimObject {
  geometry::TriangleMesh mesh;  ///< the object (its volume, centroid and inertia)
  /// Convex collision pieces in O; empty = the convex hull of `mesh`.
  std::vector<geometry::TriangleMesh> parts;
};

/// What surrounds the object in a scene plan (docs/formats/scene.md): static bodies in O.
/// Empty (the default): the object alone, gravity along -z of O.
struct SimScene {
  /// Obstacles in O, each collided as its convex hull (MuJoCo's mesh collision).
  std::vector<geometry::TriangleMesh> obstacles;
  std::optional<gripper::Plane> support;  ///< the plane the object stands on, in O
  /// Unit, in O: gravity acts along -up_O (a scene's -z of W). The hold trial lifts along the
  /// support's normal, or along up_O without a support.
  Eigen::Vector3d up_O = Eigen::Vector3d::UnitZ();
};

/// A further disturbance push of a grasp: along u at an object point (or a couple about u),
/// with its prediction. By default ramped until slip, then bisected (ValidateParams
/// push_hold, push_bisections); with hold_force, one constant push held instead.
struct SimPush {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< u, in O
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();         ///< the pushed point, in O
  /// S(u) in grip-force units (the point is u's worst); a couple's in m (N m per N of grip).
  double radius = 0.0;
  /// A pure torque about u (N m; p_O unused) instead of a force at p_O.
  bool couple = false;
  /// N (N m) > 0: hold this push constant for hold_time s (after a 20 ms smooth rise) and
  /// report whether the object slipped (breaking_force = hold_force) and how far it moved.
  double hold_force = 0.0;
  double hold_time = 0.0;  ///< s
};

/// One grasp to validate: the gripper pose and the evaluator's prediction.
struct SimGrasp {
  int rank = 0;
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();  ///< gripper frame G in O
  double opening = 0.0;  ///< m, the jaw opening the fingers close from (0: the maximum)
  /// Hands: fingertip centres in G the fingers start from (the plan's `fingertips`: touching
  /// ones backed off by the clearance, the others closed); empty = every finger open.
  std::vector<Eigen::Vector3d> p_GTips;
  /// URDF jaws: the full joint vectors at the grasp and at the open end (the plan's `joints`
  /// and `open_joints`).
  Eigen::VectorXd q;
  Eigen::VectorXd q_open;
  /// URDF hands: the planned contacts (in O, inward normals) and the link each lies on (the
  /// plan's `contacts` and their `link`): the fingers with a contact close.
  std::vector<evaluator::Contact> contacts;
  std::vector<int> contact_links;
  /// S along the worst direction in grip-force units (min_radius_exact).
  double min_radius = 0.0;
  Eigen::Vector3d worst_direction = Eigen::Vector3d::Zero();  ///< u, unit, in O
  Eigen::Vector3d p_OWorst = Eigen::Vector3d::Zero();         ///< the worst vertex, in O
  bool has_worst = false;                                     ///< direction and vertex are known
  double epsilon = 0.0;                                       ///< scores, for the rank correlations
  double volume = 0.0;
  /// Pushes beyond the worst one, each from the settled grasp (e.g. validate --directions).
  std::vector<SimPush> pushes;
  /// The predictions are the margin beyond the object's weight (the plan ranked with its mass):
  /// the disturbance trial then pushes under gravity, the hand held up, as the hold trial lifts.
  bool push_under_gravity = false;
};

/// What can go wrong with one grasp's simulation. Not errors: a result.
enum class SimStatus {
  kOk,            ///< all three trials ran
  kNoGrasp,       ///< after settling, a closing finger is more than 0.5 mm from the object
  kUnstable,      ///< MuJoCo reported an unstable simulation (bad accelerations)
  /// the grasp has no worst direction: its worst push was skipped (its further pushes ran)
  kNoPrediction,
  /// a scene's obstacle touched the hand or the object during the lift: the grasp cannot be
  /// carried away (the hold failed; no push ran)
  kBlocked,
};
/// "ok", "no_grasp", "unstable", "no_prediction", "blocked".
const char* ToString(SimStatus status);

/// What a further push measured (README.md, "grasp validate" output, `pushes[]`).
struct PushValidation {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< u, unit, in O
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();         ///< the pushed point, in O
  double predicted_force = 0.0;                          ///< N, S(u) x grip force
  /// N (N m for a couple); nullopt: no slip up to max_push grip forces (or, held, no slip)
  std::optional<double> breaking_force;
  std::optional<double> force_ratio;  ///< breaking / predicted
  double slip_distance = 0.0;         ///< m, when the push stopped (held: the largest)
  double slip_angle = 0.0;            ///< deg
};

/// One grasp's validation (README.md, "grasp validate" output).
struct GraspValidation {
  int rank = 0;
  SimStatus status = SimStatus::kOk;
  std::string message;         ///< detail for non-ok statuses
  bool hold_success = false;   ///< the object stayed in the hand through lift and shake
  double hold_distance = 0.0;  ///< m, largest centroid displacement in the hand during hold
  double hold_angle = 0.0;     ///< deg, largest rotation in the hand during hold
  /// m, largest distance between the palm and the mocap target it is welded to during hold
  /// (how closely the hand followed the lift and shake).
  double hand_lag = 0.0;
  /// N: the push at slip; nullopt when the object did not slip up to max_push grip forces.
  std::optional<double> breaking_force;
  /// The object's motion in the hand when the push stopped (at slip, or at the push limit):
  /// centroid displacement (m) and rotation (deg).
  double slip_distance = 0.0;
  double slip_angle = 0.0;
  double predicted_force = 0.0;  ///< N, S along the pushed direction x grip force
  /// breaking / predicted; nullopt without a breaking force or a positive prediction.
  std::optional<double> force_ratio;
  double squeeze = 0.0;          ///< N, each closing finger's force (grip force / closing fingers)
  double max_penetration = 0.0;  ///< m, deepest object-gripper penetration in any trial
  int settle_contacts = 0;       ///< object-gripper contact points after settling
  double settle_penetration = 0.0;  ///< m, deepest object-gripper penetration after settling
  /// N, the sum of the object-gripper contacts' normal forces after settling: the grip force
  /// the simulation applied (a jaw's equals grip_force; a hand's coupled fingers can wedge the
  /// object and exceed it).
  double settle_normal_force = 0.0;
  /// How far the object moved in the hand while the fingers closed and settled, from the
  /// planned X_OG: centroid displacement (m) and rotation (deg). Large values mean the simulated
  /// grasp is not the planned one.
  double settle_distance = 0.0;
  double settle_angle = 0.0;
  std::vector<PushValidation> pushes;  ///< the grasp's further pushes, in its order
  double sim_seconds = 0.0;            ///< simulated time, all trials
  double wall_seconds = 0.0;           ///< wall-clock time of this grasp
};

/// A validation run.
struct ValidateRequest {
  const SimObject* object = nullptr;  ///< not owned
  /// A parallel jaw (boxes, collision meshes or a URDF), a built-in hand or a URDF hand, with
  /// a grip force.
  gripper::Gripper gripper;
  std::vector<SimGrasp> grasps;
  SimScene scene;  ///< what surrounds the object (default: nothing)
  ValidateParams params;
  /// Called from one thread with (grasps done, grasps in all); may be empty.
  std::function<void(int, int)> progress;
  /// Not owned; may be null. Once true, grasps not yet started are not simulated (the ones in
  /// flight finish: a second or two) and the result holds the finished ones.
  const std::atomic<bool>* cancel = nullptr;
};

/// What a run produces.
struct ValidateResult {
  std::vector<GraspValidation> validations;  ///< in the request's order
  /// The request's index of each validation: every grasp's, unless cancelled.
  std::vector<int> indices;
  bool cancelled = false;  ///< the cancel flag stopped the run: `validations` is a part
  std::string collision;    ///< "convex_hull" or "parts": the object's collision geometry
  double mass = 0.0;        ///< kg, object mass simulated
  double grip_force = 0.0;  ///< N, total normal force (split evenly over the closing fingers)
  /// Spearman rank correlation of each score with the breaking force over the grasps with one
  /// (nullopt for fewer than 3 such grasps or a constant score).
  std::optional<double> spearman_min_radius;
  std::optional<double> spearman_epsilon;
  std::optional<double> spearman_volume;
  double hold_success_rate = 0.0;     ///< fraction of grasps held
  std::vector<std::string> warnings;  ///< e.g. a non-convex object collided as its hull
};

/// Most MuJoCo steps one trial may take: the close, settle and hold of a grasp, or one push
/// with its bisection. The defaults take about 17,000 and 46,000 (70 N grip); legal options
/// could ask for hours of simulation per grasp.
constexpr double kMaxTrialSteps = 1e6;

/// Upper bounds of the steps of a grasp's trials under `params` with the total grip force
/// `grip_force` (N): the close, settle and hold; a ramped push that never slips, with its
/// bisection; a constant push held `hold_time` s.
struct TrialSteps {
  double hold = 0.0;
  double push = 0.0;
  double held_push = 0.0;
};
TrialSteps EstimateTrialSteps(const ValidateParams& params, double grip_force, double hold_time);

/// Validates every grasp: builds a MuJoCo model per grasp (MJCF in memory, README.md
/// "Physics validation") and runs the three trials. Deterministic: the same request gives the
/// same numbers for any thread count. Never prints.
/// @throws std::invalid_argument for a bad parameter (ValidateValidateParams), a gripper
///         without a grip force, a URDF grasp without its joint vectors (or a
///         URDF hand's without its contacts' links), a hand grasp whose fingertips do not
///         match the hand's fingers, an object with no volume, or a part
///         with fewer than 4 non-coplanar points, or trials longer than kMaxTrialSteps
///         (naming the options to change); std::runtime_error for a MuJoCo error (one
///         line, "MuJoCo: ...").
ValidateResult Validate(const ValidateRequest& request);

/// The simulation of a planned grasp: its pose, opening, fingertips, joints and contacts, its
/// scores, and its worst direction at its worst vertex of `mesh` (the planned object's mesh;
/// has_worst is false for a vertex outside it or a zero direction). No further pushes.
SimGrasp SimGraspFromPlanned(const planner::PlannedGrasp& grasp,
                             const geometry::TriangleMesh& mesh);

/// Spearman rank correlation of x and y (average ranks for ties); nullopt for fewer than 3
/// pairs or a constant x or y.
/// @pre x.size() == y.size().
std::optional<double> SpearmanCorrelation(const std::vector<double>& x,
                                          const std::vector<double>& y);

}  // namespace grasp::validate
