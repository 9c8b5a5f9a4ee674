#include "validate/grasp_trials.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include "gripper/kinematic_gripper.h"
#include "validate/mjcf_surroundings.h"
#include "validate/mujoco_model.h"

namespace grasp::validate {
namespace {

constexpr double kGravity = 9.81;     ///< m/s^2, along -z of the world (O)
constexpr double kHoldRest = 0.2;     ///< s, still after the shake before the hold is judged
constexpr double kCloseDwell = 0.05;  ///< s, every finger touching before the object is let go
constexpr double kTouchGap = 0.0005;  ///< m, a settled finger this close touches the object
constexpr double kDeg = M_PI / 180.0;

/// Owns a compiled model and its data.
struct Sim {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int object = -1, palm = -1, target = -1;
  std::vector<int> finger_of_body;  ///< per body: the finger whose body it is, or -1
  int num_fingers = 0;
  std::vector<int> hand_bodies;  ///< the palm and every body under it
  /// Disturbance trial: push under gravity (the prediction is the margin beyond the weight).
  bool push_under_gravity = false;
  /// A scene plan's surroundings: the obstacles' geoms and the support's (-1: none).
  std::vector<int> obstacle_geoms;
  int support_geom = -1;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();    ///< unit, in O: gravity along -up
  Eigen::Vector3d lift = Eigen::Vector3d::UnitZ();  ///< unit, in O: the hold trial's lift
  ~Sim() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

/// Compiles the scene's MJCF through MuJoCo's virtual file system (nothing touches the disk)
/// and sets its start.
void LoadScene(const Scene& scene, Sim* sim) {
  sim->m = CompileMjcf(scene.mjcf);
  sim->d = mj_makeData(sim->m);
  sim->object = mj_name2id(sim->m, mjOBJ_BODY, kObjectBody);
  sim->palm = mj_name2id(sim->m, mjOBJ_BODY, kPalmBody);
  sim->target = mj_name2id(sim->m, mjOBJ_BODY, kTargetBody);
  sim->finger_of_body.assign(sim->m->nbody, -1);
  sim->num_fingers = static_cast<int>(scene.finger_bodies.size());
  for (int f = 0; f < sim->num_fingers; ++f) {
    for (const std::string& name : scene.finger_bodies[f]) {
      const int body = mj_name2id(sim->m, mjOBJ_BODY, name.c_str());
      if (body >= 0) sim->finger_of_body[body] = f;
    }
  }
  for (int b = 0; b < sim->m->nbody; ++b) {
    if (sim->m->body_rootid[b] == sim->palm) sim->hand_bodies.push_back(b);
  }
  for (int k = 0;; ++k) {
    const std::string name = kObstaclePrefix + std::to_string(k);
    const int geom = mj_name2id(sim->m, mjOBJ_GEOM, name.c_str());
    if (geom < 0) break;
    sim->obstacle_geoms.push_back(geom);
  }
  sim->support_geom = mj_name2id(sim->m, mjOBJ_GEOM, kSupportGeom);
  for (const auto& [name, value] : scene.start) {
    const int joint = mj_name2id(sim->m, mjOBJ_JOINT, name.c_str());
    if (joint >= 0) sim->d->qpos[sim->m->jnt_qposadr[joint]] = value;
  }
  for (int a = 0; a < sim->m->nu && a < static_cast<int>(scene.ctrl.size()); ++a) {
    sim->d->ctrl[a] = scene.ctrl[a];
  }
}

/// The object in the hand: X_GO from the palm's and the object's poses.
Eigen::Isometry3d ObjectInHand(const Sim& s) {
  return BodyPose(s.d, s.palm).inverse() * BodyPose(s.d, s.object);
}

/// How far the object moved in the hand since `X_GO_ref`: its centre of mass (m) and its
/// rotation (deg).
struct Motion {
  double distance = 0.0;
  double angle = 0.0;
};
Motion MotionInHand(const Sim& s, const Eigen::Isometry3d& X_GO_ref, const Eigen::Vector3d& p_OCm) {
  const Eigen::Isometry3d X_GO = ObjectInHand(s);
  Motion motion;
  motion.distance = (X_GO * p_OCm - X_GO_ref * p_OCm).norm();
  motion.angle = Eigen::AngleAxisd(X_GO_ref.linear().transpose() * X_GO.linear()).angle() / kDeg;
  return motion;
}

/// Object-gripper contacts: deepest penetration (m) and the count per finger.
struct ContactSummary {
  double penetration = 0.0;
  int total = 0;
  double normal_force = 0.0;    ///< N, the sum of the contacts' normal forces
  std::vector<int> per_finger;  ///< per finger of the scene
};
ContactSummary Contacts(const Sim& s, bool forces = false) {
  ContactSummary c;
  c.per_finger.assign(s.num_fingers, 0);
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& contact = s.d->contact[i];
    const int b1 = s.m->geom_bodyid[contact.geom1];
    const int b2 = s.m->geom_bodyid[contact.geom2];
    if (b1 != s.object && b2 != s.object) continue;
    const int other = b1 == s.object ? b2 : b1;
    if (other == 0) continue;  // the scene's obstacles and support (the world's geoms)
    if (s.finger_of_body[other] >= 0) ++c.per_finger[s.finger_of_body[other]];
    c.penetration = std::max(c.penetration, -contact.dist);
    ++c.total;
    if (forces) {
      mjtNum force[6];
      mj_contactForce(s.m, s.d, i, force);
      c.normal_force += force[0];
    }
  }
  return c;
}

/// True when a geom of finger `finger` is within `margin` of one of the object's (MuJoCo's
/// narrow phase on every pair, at the current poses).
bool FingerNear(const Sim& s, int finger, double margin) {
  mjContact found[mjMAXCONPAIR];
  for (int g = 0; g < s.m->ngeom; ++g) {
    if (s.finger_of_body[s.m->geom_bodyid[g]] != finger) continue;
    for (int o = 0; o < s.m->ngeom; ++o) {
      if (s.m->geom_bodyid[o] != s.object) continue;
      // the collision table is filled for type(g1) <= type(g2)
      const bool swap = s.m->geom_type[g] > s.m->geom_type[o];
      const int g1 = swap ? o : g, g2 = swap ? g : o;
      const mjfCollision collide = mjCOLLISIONFUNC[s.m->geom_type[g1]][s.m->geom_type[g2]];
      if (collide != nullptr && collide(s.m, s.d, found, g1, g2, margin) > 0) return true;
    }
  }
  return false;
}

/// Gravity along -up, or none.
void SetGravity(const Sim& s, bool on) {
  for (int k = 0; k < 3; ++k) s.m->opt.gravity[k] = on ? -kGravity * s.up[k] : 0.0;
}

/// Holds the hand up against gravity (the arm's job): a force on every body of the hand.
void CompensateHand(const Sim& s) {
  for (int body : s.hand_bodies) {
    for (int k = 0; k < 3; ++k) {
      s.d->xfrc_applied[6 * body + k] = -s.m->body_mass[body] * s.m->opt.gravity[k];
    }
  }
}

/// True when an obstacle of the scene touches the hand or the object (the support aside).
bool ObstacleTouches(const Sim& s) {
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& contact = s.d->contact[i];
    for (int obstacle : s.obstacle_geoms) {
      if (contact.geom1 == obstacle || contact.geom2 == obstacle) return true;
    }
  }
  return false;
}

/// Takes the scene's obstacles and support out of the collisions: once lifted, the object is
/// carried clear of them, and the pushes test the grasp alone, as the evaluator predicts it.
void RemoveSurroundings(const Sim& s) {
  std::vector<int> geoms = s.obstacle_geoms;
  if (s.support_geom >= 0) geoms.push_back(s.support_geom);
  for (int g : geoms) s.m->geom_contype[g] = s.m->geom_conaffinity[g] = 0;
}

bool Unstable(const Sim& s) {
  return s.d->warning[mjWARN_BADQACC].number > 0 || s.d->warning[mjWARN_BADQPOS].number > 0 ||
         s.d->warning[mjWARN_BADQVEL].number > 0;
}

/// Steps once and tracks the deepest penetration.
void Step(const Sim& s, double* max_penetration) {
  mj_step(s.m, s.d);
  *max_penetration = std::max(*max_penetration, Contacts(s).penetration);
}

/// Sets the mocap target at `X_WG`.
void SetTarget(const Sim& s, const Eigen::Isometry3d& X_WG) {
  const int mocap = s.m->body_mocapid[s.target];
  const Eigen::Quaterniond q(X_WG.linear());
  for (int k = 0; k < 3; ++k) s.d->mocap_pos[3 * mocap + k] = X_WG.translation()[k];
  s.d->mocap_quat[4 * mocap] = q.w();
  s.d->mocap_quat[4 * mocap + 1] = q.x();
  s.d->mocap_quat[4 * mocap + 2] = q.y();
  s.d->mocap_quat[4 * mocap + 3] = q.z();
}

/// The hold trajectory of the hand at time t from the settled pose X_WG0: a smooth lift along
/// the unit `up` (in the world), then shake_cycles sine oscillations along x, y, z of the world
/// and about x_G, y_G, z_G.
/// @returns false once the trajectory is over.
bool HoldTarget(const ValidateParams& p, const Eigen::Isometry3d& X_WG0, const Eigen::Vector3d& up,
                double t, Eigen::Isometry3d* X_WG) {
  *X_WG = X_WG0;
  const double lift = std::min(t / p.lift_time, 1.0);
  X_WG->translation() += p.lift_height * lift * lift * (3.0 - 2.0 * lift) * up;
  double tau = t - p.lift_time;
  if (tau < 0.0) return true;
  const double axis_time = p.shake_cycles / p.shake_frequency;
  const int axis = axis_time > 0.0 ? static_cast<int>(tau / axis_time) : 6;
  if (axis >= 6) return tau < 6 * axis_time + kHoldRest;
  const double phase = std::sin(2.0 * M_PI * p.shake_frequency * (tau - axis * axis_time));
  if (axis < 3) {
    X_WG->translation()[axis] += p.shake_amplitude * phase;
  } else {
    X_WG->rotate(Eigen::AngleAxisd(p.shake_angle * kDeg * phase, Eigen::Vector3d::Unit(axis - 3)));
  }
  return true;
}

/// m, a couple is ramped and limited as a force at this arm would be: at push_rate x kCoupleArm
/// N m/s up to max_push grip forces x kCoupleArm.
constexpr double kCoupleArm = 0.01;

/// What one disturbance push measured.
struct PushOutcome {
  std::optional<double> breaking_force;  ///< N (N m); nullopt: no slip up to the limit
  std::optional<double> force_ratio;     ///< breaking / predicted (a positive prediction)
  double slip_distance = 0.0;            ///< m, at slip or at the limit
  double slip_angle = 0.0;               ///< deg
  bool unstable = false;
};

/// What one load history did: whether the object slipped, at what load, and how far it moved.
struct LoadRun {
  bool slipped = false;
  bool unstable = false;
  double load = 0.0;  ///< N (N m), the load when it slipped or ended
  Motion motion;      ///< at slip or at the end
  Motion largest;     ///< the largest motion during the run
};

/// From the settled state, without gravity (with it, the hand held up, when
/// s.push_under_gravity): a push along u (in O, turned with the object) at the object point
/// p_O, or a couple about u, of magnitude load(t) (t from the start) until the object moves
/// more than the slip thresholds in the hand or load(t) < 0 (the history is over).
template <typename Load>
LoadRun RunLoad(Sim& s, const mjData* settled, const Eigen::Isometry3d& X_WG_settled,
                const Eigen::Isometry3d& X_GO_settled, const Eigen::Vector3d& p_OCm,
                const ValidateParams& p, const Eigen::Vector3d& u_O, const Eigen::Vector3d& p_O,
                bool couple, const Load& load, double* sim_time, double* max_penetration) {
  LoadRun run;
  SetGravity(s, s.push_under_gravity);
  mj_copyData(s.d, s.m, settled);
  SetTarget(s, X_WG_settled);
  CompensateHand(s);
  const Eigen::Vector3d u = u_O.normalized();
  const double t0 = s.d->time;
  for (double value = load(0.0); value >= 0.0; value = load(s.d->time - t0)) {
    run.load = value;
    // the push follows the object: at the point, along u turned with the object
    const Eigen::Isometry3d X_WO = BodyPose(s.d, s.object);
    const Eigen::Vector3d u_W = X_WO.linear() * u;
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero(), torque = value * u_W;
    if (!couple) {
      const Eigen::Vector3d p_W = X_WO * p_O;
      f_W = value * u_W;
      const Eigen::Vector3d com(s.d->xipos[3 * s.object], s.d->xipos[3 * s.object + 1],
                                s.d->xipos[3 * s.object + 2]);
      torque = (p_W - com).cross(f_W);
    }
    for (int k = 0; k < 3; ++k) {
      s.d->xfrc_applied[6 * s.object + k] = f_W[k];
      s.d->xfrc_applied[6 * s.object + 3 + k] = torque[k];
    }
    Step(s, max_penetration);
    *sim_time += p.timestep;
    if (Unstable(s)) {
      run.unstable = true;
      return run;
    }
    run.motion = MotionInHand(s, X_GO_settled, p_OCm);
    run.largest.distance = std::max(run.largest.distance, run.motion.distance);
    run.largest.angle = std::max(run.largest.angle, run.motion.angle);
    if (run.motion.distance > p.slip_distance || run.motion.angle > p.slip_angle) {
      run.slipped = true;
      return run;
    }
  }
  return run;
}

/// Trial 3: the push ramped from 0 at push_rate until the object slips (or the push exceeds
/// `limit`), then the breaking force bisected in [0, the ramp's] with constant pushes, each
/// rising over kPushRise and held push_hold (it holds when the object does not slip): the
/// ramp reads high by the time the object takes to move the slip distance. `predicted` (N)
/// gives the ratio. Couples (N m) ramp at push_rate x kCoupleArm.
PushOutcome Push(Sim& s, const mjData* settled, const Eigen::Isometry3d& X_WG_settled,
                 const Eigen::Isometry3d& X_GO_settled, const Eigen::Vector3d& p_OCm,
                 const ValidateParams& p, const SimPush& push, double limit, double predicted,
                 double* sim_time, double* max_penetration) {
  PushOutcome out;
  auto run = [&](const auto& load) {
    return RunLoad(s, settled, X_WG_settled, X_GO_settled, p_OCm, p, push.direction, push.p_O,
                   push.couple, load, sim_time, max_penetration);
  };
  const double scale = push.couple ? kCoupleArm : 1.0;
  // a constant load held for `hold` s
  auto constant = [&](double value, double hold) {
    return run([value, hold](double t) {
      if (t > kPushRise + hold) return -1.0;
      const double x = std::min(t / kPushRise, 1.0);
      return value * x * x * (3.0 - 2.0 * x);
    });
  };
  if (push.hold_force > 0.0) {
    const LoadRun held = constant(push.hold_force, push.hold_time);
    out.unstable = held.unstable;
    if (held.slipped) out.breaking_force = held.load;
    out.slip_distance = held.largest.distance;
    out.slip_angle = held.largest.angle;
    return out;
  }
  const double rate = p.push_rate * scale, top = limit * scale;
  const LoadRun ramp = run([rate, top](double t) { return rate * t <= top ? rate * t : -1.0; });
  out.unstable = ramp.unstable;
  out.slip_distance = ramp.motion.distance;
  out.slip_angle = ramp.motion.angle;
  if (ramp.unstable || !ramp.slipped) return out;
  double lo = 0.0, hi = ramp.load;
  for (int i = 0; i < p.push_bisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    const LoadRun trial = constant(mid, p.push_hold);
    if (trial.unstable) {
      out.unstable = true;
      return out;
    }
    (trial.slipped ? hi : lo) = mid;
  }
  out.breaking_force = p.push_bisections > 0 ? 0.5 * (lo + hi) : hi;
  if (predicted > 0.0) out.force_ratio = *out.breaking_force / predicted;
  return out;
}

/// The pad elements' Winkler springs: element e of area A_e presses with kappa_e = k A_e per
/// metre of penetration (k the layer's foundation modulus). With constant impedance d and a
/// direct solref (-s, -b), MuJoCo's static contact force is s / ((1 - d) tran) x penetration,
/// tran the contact's translational inverse weight (the object's and the pad body's
/// body_invweight0, known after compiling): s = kappa_e (1 - d) tran, b = 2 sqrt(s)
/// (docs/simulation-model.md).
void SetPadStiffness(const Scene& scene, const ValidateParams& p, Sim* sim) {
  const double k = p.pad.foundation();
  const double d = kPadImpedance;
  for (const PadElement& e : scene.pad_elements) {
    const int g = mj_name2id(sim->m, mjOBJ_GEOM, e.geom.c_str());
    if (g < 0) throw std::runtime_error("MuJoCo: the scene lost pad element " + e.geom);
    const int body = sim->m->geom_bodyid[g];
    const double tran =
        sim->m->body_invweight0[2 * sim->object] + sim->m->body_invweight0[2 * body];
    const double stiffness = k * e.area * (1.0 - d) * tran;
    sim->m->geom_solref[mjNREF * g] = -stiffness;
    sim->m->geom_solref[mjNREF * g + 1] = -2.0 * std::sqrt(stiffness);
  }
}

/// Trial 1, no gravity: the fingers close with the squeeze while the object is held in place
/// (the support it rests on) until every closing finger has touched for kCloseDwell (at most
/// settle_time); then a hand's fingers are coupled, the object is released and the grasp
/// settles for settle_time. Returns the seconds simulated.
double CloseAndSettle(const Scene& built, const ValidateParams& p, Sim* sim,
                      double* max_penetration) {
  Sim& s = *sim;
  mj_forward(s.m, s.d);
  const int settle_steps = static_cast<int>(std::ceil(p.settle_time / p.timestep));
  const int dwell_steps = static_cast<int>(std::ceil(kCloseDwell / p.timestep));
  auto all_touch = [&] {
    const ContactSummary c = Contacts(s);
    for (int f = 0; f < s.num_fingers; ++f) {
      if (built.finger_closes[f] && c.per_finger[f] == 0) return false;
    }
    return true;
  };
  int close_steps = 0;
  for (int touching = 0; close_steps < settle_steps && touching < dwell_steps; ++close_steps) {
    Step(s, max_penetration);
    touching = all_touch() ? touching + 1 : 0;
  }
  for (const Scene::Coupling& c : built.couplings) {
    const int eq = mj_name2id(s.m, mjOBJ_EQUALITY, c.equality.c_str());
    const double q1 = s.d->qpos[s.m->jnt_qposadr[mj_name2id(s.m, mjOBJ_JOINT, c.joint1.c_str())]];
    const double q2 = s.d->qpos[s.m->jnt_qposadr[mj_name2id(s.m, mjOBJ_JOINT, c.joint2.c_str())]];
    mjtNum* data = s.m->eq_data + mjNEQDATA * eq;
    std::fill(data, data + mjNEQDATA, 0.0);
    data[0] = q1 - c.ratio * q2;
    data[1] = c.ratio;
    s.m->eq_active[eq] = 1;
  }
  s.m->eq_active[mj_name2id(s.m, mjOBJ_EQUALITY, kHoldWeld)] = 0;
  for (int i = 0; i < settle_steps; ++i) Step(s, max_penetration);
  return (close_steps + settle_steps) * p.timestep;
}

/// Trial 2, gravity on: the hand lifts and shakes from where it settled (X_WG_settled) while
/// the object's motion in the hand (from X_GO_settled) is tracked; stops at the first slip past
/// hold_distance or hold_angle, or an unstable step. Fills v's hold fields. In a scene, an
/// obstacle touching the hand or the object during the lift stops it (returns true: blocked);
/// after the lift the obstacles and the support are taken out (RemoveSurroundings).
bool HoldTrial(const ValidateParams& p, const Eigen::Isometry3d& X_WG_settled,
               const Eigen::Isometry3d& X_GO_settled, const Eigen::Vector3d& p_OCm, Sim* sim,
               GraspValidation* v, double* sim_time) {
  Sim& s = *sim;
  SetGravity(s, true);
  v->hold_success = true;
  const double t0 = s.d->time;
  bool lifting = true;
  // the target starts where the palm settled (the weld has held it there)
  Eigen::Isometry3d X_WG;
  while (HoldTarget(p, X_WG_settled, s.lift, s.d->time - t0, &X_WG)) {
    SetTarget(s, X_WG);
    CompensateHand(s);
    Step(s, &v->max_penetration);
    *sim_time += p.timestep;
    if (lifting && ObstacleTouches(s)) {
      v->hold_success = false;
      return true;
    }
    if (lifting && s.d->time - t0 >= p.lift_time) {
      lifting = false;
      RemoveSurroundings(s);
    }
    const Motion motion = MotionInHand(s, X_GO_settled, p_OCm);
    v->hold_distance = std::max(v->hold_distance, motion.distance);
    v->hold_angle = std::max(v->hold_angle, motion.angle);
    v->hand_lag =
        std::max(v->hand_lag, (BodyPose(s.d, s.palm).translation() - X_WG.translation()).norm());
    if (motion.distance >= p.hold_distance || motion.angle >= p.hold_angle || Unstable(s)) {
      v->hold_success = false;
      break;
    }
  }
  RemoveSurroundings(s);
  return false;
}

}  // namespace


GraspValidation SimulateGrasp(const SceneInput& scene, const SimGrasp& grasp, double grip_force) {
  const auto start = std::chrono::steady_clock::now();
  const ValidateParams& p = scene.params;
  GraspValidation v;
  v.rank = grasp.rank;
  v.predicted_force = grasp.has_worst ? grasp.min_radius * grip_force : 0.0;
  v.squeeze = scene.squeeze;
  Sim s;
  const Scene built = BuildScene(scene);
  LoadScene(built, &s);
  s.up = scene.up_O;
  s.lift = scene.support ? scene.support->normal.normalized() : scene.up_O;
  SetPadStiffness(built, p, &s);
  const Eigen::Vector3d p_OCm = scene.inertia.p_OCm;
  double sim_time = 0.0;
  auto finish = [&](SimStatus status, const std::string& message) {
    v.status = status;
    v.message = message;
    v.sim_seconds = sim_time;
    v.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return v;
  };

  // trial 1, no gravity: close, couple, release, settle
  sim_time += CloseAndSettle(built, p, &s, &v.max_penetration);
  if (Unstable(s)) return finish(SimStatus::kUnstable, "the simulation became unstable");
  const ContactSummary settled = Contacts(s, /*forces=*/true);
  v.settle_contacts = settled.total;
  v.settle_penetration = settled.penetration;
  v.settle_normal_force = settled.normal_force;
  const Motion settle_motion = MotionInHand(s, scene.X_OG.inverse(), p_OCm);
  v.settle_distance = settle_motion.distance;
  v.settle_angle = settle_motion.angle;
  // every finger that closed must touch (a jaw: both), or rest within kTouchGap (an
  // over-constrained hand can leave one unloaded)
  for (int f = 0; f < s.num_fingers; ++f) {
    if (built.finger_closes[f] && settled.per_finger[f] == 0 && !FingerNear(s, f, kTouchGap)) {
      return finish(SimStatus::kNoGrasp,
                    "after settling, a finger is more than 0.5 mm from the object");
    }
  }
  const Eigen::Isometry3d X_GO_settled = ObjectInHand(s);
  const Eigen::Isometry3d X_WG_settled = BodyPose(s.d, s.palm);
  mjData* settled_data = mj_copyData(nullptr, s.m, s.d);
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjData, DataDeleter> settled_owner(settled_data);

  // trial 2: hold, gravity on, lift and shake
  const bool blocked = HoldTrial(p, X_WG_settled, X_GO_settled, p_OCm, &s, &v, &sim_time);
  if (Unstable(s)) return finish(SimStatus::kUnstable, "the simulation became unstable");
  if (blocked) {
    return finish(SimStatus::kBlocked, "an obstacle of the scene touched the hand or the object "
                                       "during the lift");
  }

  // trial 3: from the settled grasp, no gravity (or under gravity, when the prediction is the
  // margin beyond the weight), push at the worst vertex along u (then the further pushes,
  // which run without a worst direction too)
  if (!grasp.has_worst && grasp.pushes.empty()) {
    return finish(SimStatus::kNoPrediction, "the grasp has no worst direction and vertex");
  }
  const double limit = p.max_push * grip_force;
  s.push_under_gravity = grasp.push_under_gravity;
  auto push = [&](const SimPush& what, double predicted) {
    return Push(s, settled_data, X_WG_settled, X_GO_settled, p_OCm, p, what, limit, predicted,
                &sim_time, &v.max_penetration);
  };
  SimPush worst_push;
  worst_push.direction = grasp.worst_direction;
  worst_push.p_O = grasp.p_OWorst;
  if (grasp.has_worst) {
    const PushOutcome worst = push(worst_push, v.predicted_force);
    if (worst.unstable) return finish(SimStatus::kUnstable, "the simulation became unstable");
    v.breaking_force = worst.breaking_force;
    v.force_ratio = worst.force_ratio;
    v.slip_distance = worst.slip_distance;
    v.slip_angle = worst.slip_angle;
  }
  // the further pushes, each from the settled grasp
  for (const SimPush& extra : grasp.pushes) {
    const double predicted = extra.radius * grip_force;
    const PushOutcome outcome = push(extra, predicted);
    if (outcome.unstable) return finish(SimStatus::kUnstable, "the simulation became unstable");
    v.pushes.push_back({extra.direction.normalized(), extra.p_O, predicted, outcome.breaking_force,
                        outcome.force_ratio, outcome.slip_distance, outcome.slip_angle});
  }
  if (!grasp.has_worst) {
    return finish(SimStatus::kNoPrediction,
                  "the grasp has no worst direction and vertex (only its further pushes ran)");
  }
  return finish(SimStatus::kOk, "");
}

}  // namespace grasp::validate
