#include "planner/kinematic_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "common/assert.h"
#include "planner/antipodal_sampler.h"
#include "planner/contact_patch.h"
#include "planner/multi_finger_sampler.h"
#include "planner/pad_patch.h"
#include "planner/plan_params.h"

namespace grasp::planner {
namespace {

/// Conservative-advancement steps per finger before giving up (grazing paths).
constexpr int kMaxSteps = 200;
/// Casts of the pad rays while the joint value of the touch settles.
constexpr int kMaxPadCasts = 4;
/// s: the touch has settled when a cast moves it less than this.
constexpr double kSettled = 1e-6;
/// m: box-face rays start this far behind the face (the face may be a rounding away from it).
constexpr double kFaceBack = 1e-4;

const gripper::KinematicGripper& KinematicOf(const PlannerModel& model) {
  GRASP_ASSERT(model.gripper().gripper.kinematic != nullptr);
  return *model.gripper().gripper.kinematic;
}

/// The inward normal at a surface point of triangle f, oriented to point away from p_OFrom.
Eigen::Vector3d InwardNormal(const geometry::TriangleMesh& mesh, int f, const Eigen::Vector3d& p_ON,
                             const Eigen::Vector3d& p_OFrom) {
  Eigen::Vector3d n = p_ON - p_OFrom;
  if (f >= 0 && f < mesh.num_triangles()) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    const Eigen::Vector3d face = (b - a).cross(c - a);
    if (face.norm() > 0.0) n = face.dot(p_ON - p_OFrom) >= 0.0 ? face : Eigen::Vector3d(-face);
  }
  return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
}

/// The contacts of one touching link: per shape within `touch` of the object, a sphere's
/// nearest point, a box face's patch, or another shape's nearest point.
void AddLinkContacts(const PlannerModel& model, const PlanParams& params,
                     const gripper::KinematicGripper& g, int link, const Eigen::Isometry3d& X_OG,
                     const std::vector<gripper::CollisionShape>& shapes_G, double touch,
                     GraspCandidate* candidate) {
  const AntipodalParams& ap = params.antipodal;
  const Eigen::Vector3d x_G = X_OG.linear().col(0);
  for (int i : g.link_shapes[link]) {
    const gripper::CollisionShape& shape = shapes_G[i];
    const gripper::ObjectCollider::ShapeDistance d = model.collider().DistanceToShape(shape, X_OG);
    if (d.distance > touch) continue;
    const Eigen::Isometry3d X_OS = X_OG * shape.X_GS;
    std::vector<evaluator::Contact> contacts;
    if (shape.kind == gripper::ShapeKind::kBox && d.triangle >= 0) {
      // the box face nearest the object, and its patch
      const Eigen::Vector3d p_S = X_OS.inverse() * d.p_ON;
      const Eigen::Vector3d half = 0.5 * shape.size;
      int k = 0;
      for (int axis = 1; axis < 3; ++axis) {
        if (std::abs(p_S(axis)) / half(axis) > std::abs(p_S(k)) / half(k)) k = axis;
      }
      const double sign = p_S(k) >= 0.0 ? 1.0 : -1.0;
      const int kx = (k + 1) % 3, kz = (k + 2) % 3;
      Eigen::Isometry3d X_SF = Eigen::Isometry3d::Identity();
      X_SF.linear().col(0) = Eigen::Vector3d::Unit(kx);
      X_SF.linear().col(1) = sign * Eigen::Vector3d::Unit(k);
      X_SF.linear().col(2) = X_SF.linear().col(0).cross(X_SF.linear().col(1));
      X_SF.translation() = sign * half(k) * Eigen::Vector3d::Unit(k);
      // every hit within pad_tolerance of the face (which touches within `touch`)
      const double reach = ap.pad_tolerance + touch;
      const FacePatch patch =
          CastFacePatch(model.rays(), X_OS * X_SF, Eigen::Vector2d(half(kx), half(kz)), ap.pad_rays,
                        kFaceBack, reach, reach + kFaceBack, ap.max_pad_contacts, x_G);
      if (!patch.hits.empty()) {
        int next_patch = 0;
        for (const evaluator::Contact& c : candidate->contacts) {
          next_patch = std::max(next_patch, c.patch + 1);
        }
        CornerParams corners;
        corners.pad_tolerance = reach + kFaceBack;
        corners.corner_tolerance = 1e-9 * std::max(half(kx), half(kz));
        corners.max_corners = ap.max_pad_contacts;
        contacts =
            PadContacts(patch.hits, ap.pad, PadLoad(model.gripper().gripper), next_patch, corners);
      }
    }
    if (contacts.empty()) {
      // one contact at the nearest point
      evaluator::Contact c;
      c.p_OC = d.p_ON;
      c.n_C = shape.kind == gripper::ShapeKind::kSphere
                  ? Eigen::Vector3d((d.p_ON - X_OS.translation()).normalized())
                  : InwardNormal(model.object().mesh, d.triangle, d.p_ON, X_OS.translation());
      if (!c.n_C.allFinite() || c.n_C.norm() == 0.0) {
        c.n_C = InwardNormal(model.object().mesh, d.triangle, d.p_ON, X_OS.translation());
      }
      c.t_C = x_G;
      contacts.push_back(c);
    }
    for (const evaluator::Contact& c : contacts) {
      candidate->contacts.push_back(c);
      candidate->contact_links.push_back(link);
    }
  }
}

/// The largest distance between two contacts.
double ContactSpan(const std::vector<evaluator::Contact>& contacts) {
  double width = 0.0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    for (std::size_t j = i + 1; j < contacts.size(); ++j) {
      width = std::max(width, (contacts[i].p_OC - contacts[j].p_OC).norm());
    }
  }
  return width;
}

/// Whether a moving link of the open hand touches the object or (closed mesh) is inside it.
bool OpenHandTouches(const PlannerModel& model, const gripper::KinematicGripper& g,
                     const Eigen::Isometry3d& X_OG, const KinematicScratch& scratch) {
  std::vector<gripper::CollisionShape> moving;
  for (const gripper::KinematicFinger& finger : g.fingers) {
    for (int link : finger.moving_links) {
      for (int i : g.link_shapes[link]) moving.push_back(scratch.shapes_G[i]);
    }
  }
  // (FirstCollision takes the shapes as solids: inside the closed object counts)
  return model.collider().FirstCollision(moving, X_OG) >= 0;
}

/// A finger's conservative advancement: where it is on its path and, per moving link, a lower
/// bound of its distance to the object there (`fresh` when computed at this s, else carried
/// over from an earlier s less the most the link can have moved since).
struct FingerAdvance {
  double s = 0.0;
  std::vector<double> bound;
  std::vector<char> fresh;
  int touched = -1;  ///< the link within the touch tolerance
  bool done = false;
  int queries = 0;
};

/// The step finger f may take from its s (the gripper posed with it there): the least bound /
/// speed over its moving links, recomputing the bound of the limiting link while it is stale.
/// Marks the finger done when the limiting link's fresh bound is within `touch`.
double FingerStep(const PlannerModel& model, const gripper::KinematicGripper& g, int f,
                  const Eigen::Isometry3d& X_OG, const KinematicScratch& scratch, double touch,
                  FingerAdvance* a) {
  const gripper::KinematicFinger& finger = g.fingers[f];
  for (;;) {
    int limiting = -1;
    double step = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < finger.moving_links.size(); ++k) {
      if (!(finger.link_speed[k] > 0.0) || g.link_shapes[finger.moving_links[k]].empty()) continue;
      const double allowed = std::max(0.0, a->bound[k]) / finger.link_speed[k];
      if (allowed < step) {
        step = allowed;
        limiting = static_cast<int>(k);
      }
    }
    if (limiting < 0) return step;
    if (!a->fresh[limiting]) {
      const PathClearance c = ComputePathClearance(model, g, X_OG, {finger.moving_links[limiting]},
                                                   {finger.link_speed[limiting]}, scratch);
      a->bound[limiting] = c.distances[0];
      a->fresh[limiting] = 1;
      ++a->queries;
      continue;
    }
    if (a->bound[limiting] <= touch) {
      a->touched = finger.moving_links[limiting];
      a->done = true;
      return 0.0;
    }
    return step;
  }
}

/// Moves the finger on by `step`: every bound shrinks by the most its link can move.
void Advance(const gripper::KinematicFinger& finger, double step, FingerAdvance* a) {
  a->s = std::min(1.0, a->s + step);
  for (std::size_t k = 0; k < a->bound.size(); ++k) {
    a->bound[k] -= finger.link_speed[k] * step;
    a->fresh[k] = 0;
  }
  if (a->s >= 1.0) a->done = true;  // fully closed without touching
}

}  // namespace

KinematicClosing CloseKinematicPads(const PlannerModel& model, const PlanParams& params,
                                    const Eigen::Isometry3d& X_OG, double s_open, double s_guess,
                                    KinematicScratch* scratch) {
  const gripper::KinematicGripper& g = KinematicOf(model);
  const AntipodalParams& ap = params.antipodal;
  const Eigen::Vector3d x_G = X_OG.linear().col(0);
  KinematicClosing out;

  // the open faces: where the rays start
  gripper::ComputeKinematics(g.tree(), gripper::ActuatedAlongPath(g, s_open), &scratch->fk);
  double y_open[2];
  for (int pad = 0; pad < 2; ++pad)
    y_open[pad] = gripper::PadFaceInG(g, pad, scratch->fk.X_RL).translation().y();
  const double opening = y_open[0] - y_open[1];

  // cast from the faces placed as at the touch until the touch's joint value settles
  double s_touch = s_guess, width = 0.0;
  FacePatch patch[2];
  std::array<Eigen::Vector3d, 2> e_O;  // the directions the pads push, in O
  for (int cast = 0; cast < kMaxPadCasts; ++cast) {
    gripper::ComputeKinematics(g.tree(), gripper::ActuatedAlongPath(g, s_touch), &scratch->fk);
    for (int pad = 0; pad < 2; ++pad) {
      Eigen::Isometry3d X_GF = gripper::PadFaceInG(g, pad, scratch->fk.X_RL);
      X_GF.translation().y() = y_open[pad];
      e_O[pad] = (X_OG * X_GF).linear().col(1);
      patch[pad] =
          CastFacePatch(model.rays(), X_OG * X_GF, g.pads[pad].half_size, ap.pad_rays, 0.0, opening,
                        ap.pad_tolerance, ap.max_pad_contacts, x_G, g.pads[pad].outline);
      if (patch[pad].inside) {
        out.reason = Rejection::kPadInside;
        return out;
      }
      if (patch[pad].contacts.empty()) {
        out.reason = Rejection::kTooFewContacts;
        return out;
      }
    }
    const double y_left = y_open[0] - patch[0].touch;
    const double y_right = y_open[1] + patch[1].touch;
    if (y_left < y_right) {  // the pads would cross: the object is between them twice
      out.reason = Rejection::kPadInside;
      return out;
    }
    width = y_left - y_right;
    const double s_next = gripper::SolvePadGap(g, width, &scratch->fk);
    const bool settled = std::abs(s_next - s_touch) < kSettled;
    s_touch = s_next;
    if (settled) break;
  }

  // G moved along y_G so that both faces touch at s_touch
  gripper::ComputeKinematics(g.tree(), gripper::ActuatedAlongPath(g, s_touch), &scratch->fk);
  const double y_left = y_open[0] - patch[0].touch, y_right = y_open[1] + patch[1].touch;
  const double shift =
      0.5 * ((y_left - gripper::PadFaceInG(g, 0, scratch->fk.X_RL).translation().y()) +
             (y_right - gripper::PadFaceInG(g, 1, scratch->fk.X_RL).translation().y()));
  GraspCandidate candidate;
  candidate.X_OG = X_OG;
  candidate.X_OG.translation() += shift * X_OG.linear().col(1);
  candidate.width = width;
  candidate.opening = opening;
  CornerParams corners;
  corners.pad_tolerance = ap.pad_tolerance;
  corners.corner_tolerance =
      1e-9 * std::max(g.pads[0].half_size.maxCoeff(), g.pads[1].half_size.maxCoeff());
  corners.max_corners = ap.max_pad_contacts;
  const JawContacts pressed =
      ComputeJawContacts({patch[0].hits, patch[1].hits}, e_O, ap.pad,
                         PadLoad(model.gripper().gripper), params.eval.friction.mu, corners);
  if (!pressed.held) {
    out.reason = Rejection::kSqueezeNotHeld;
    return out;
  }
  for (int pad = 0; pad < 2; ++pad) {
    for (const evaluator::Contact& c : pressed.contacts[pad]) {
      candidate.contacts.push_back(c);
      candidate.contact_links.push_back(g.pads[pad].link);
    }
  }
  candidate.q = gripper::JointValuesFromActuated(g.tree(), gripper::ActuatedAlongPath(g, s_touch));
  candidate.q_open =
      gripper::JointValuesFromActuated(g.tree(), gripper::ActuatedAlongPath(g, s_open));
  out.candidate = std::move(candidate);
  return out;
}

std::vector<GraspCandidate> SampleKinematicJaw(const PlannerModel& model, const PlanParams& params,
                                               std::mt19937_64& rng, int draw,
                                               RejectionCounts* rejections) {
  const gripper::KinematicGripper& g = KinematicOf(model);
  GRASP_ASSERT(g.kind == gripper::GripperKind::kParallelJaw);
  std::vector<GraspCandidate> candidates;
  auto reject = [&](Rejection r) { ++(*rejections)[static_cast<int>(r)]; };
  const std::optional<AntipodalPair> pair =
      SampleAntipodalPair(model, g.max_span, params.eval.friction.mu, rng, rejections);
  if (!pair) return candidates;

  // the joint values: open just wide enough, the touch expected at the pair's width
  KinematicScratch scratch;
  const double opening = std::min(g.max_span, pair->width + 2.0 * params.antipodal.opening_margin);
  const double s_open = gripper::SolvePadGap(g, opening, &scratch.fk);
  const double s_guess = gripper::SolvePadGap(g, pair->width, &scratch.fk);
  gripper::ComputeKinematics(g.tree(), gripper::ActuatedAlongPath(g, s_guess), &scratch.fk);
  const Eigen::Vector3d p_GMid = 0.5 * (gripper::PadFaceInG(g, 0, scratch.fk.X_RL).translation() +
                                        gripper::PadFaceInG(g, 1, scratch.fk.X_RL).translation());

  // the pads' midpoint on the pair's centre, at every approach angle
  const int angles = std::max(params.antipodal.approach_angles, 1);
  for (int k = 0; k < angles; ++k) {
    Eigen::Isometry3d X_OG = AntipodalPose(*pair, k, angles);
    X_OG.translation() -= X_OG.linear() * p_GMid;
    KinematicClosing closing = CloseKinematicPads(model, params, X_OG, s_open, s_guess, &scratch);
    if (!closing.candidate) {
      reject(closing.reason);
      continue;
    }
    GraspCandidate& c = *closing.candidate;
    c.draw = draw;
    c.variant = k;
    c.X_OGPregrasp = c.X_OG;
    c.X_OGPregrasp.translation() -= params.collision.standoff * c.X_OG.linear().col(2);
    candidates.push_back(std::move(c));
  }
  return candidates;
}

KinematicClosing CloseKinematicFingers(const PlannerModel& model, const PlanParams& params,
                                       const Eigen::Isometry3d& X_OG, KinematicScratch* scratch) {
  const gripper::KinematicGripper& g = KinematicOf(model);
  const double touch = params.hand.touch_tolerance;
  const int count = static_cast<int>(g.fingers.size());
  KinematicClosing out;

  // the open hand must be clear of the object
  Eigen::VectorXd& q_a = scratch->q_a;
  q_a = g.q_open;
  PoseGripper(g, q_a, scratch);
  if (OpenHandTouches(model, g, X_OG, *scratch)) {
    out.reason = Rejection::kPadInside;
    return out;
  }

  // every finger from its open end, all bounds stale
  std::vector<FingerAdvance> fingers(count);
  for (int f = 0; f < count; ++f) {
    const std::size_t links = g.fingers[f].moving_links.size();
    fingers[f].bound.assign(links, 0.0);
    fingers[f].fresh.assign(links, 0);
  }
  if (g.params.closing == gripper::HandClosing::kIndependent) {
    // one finger after the other; the others stay where they are
    for (int f = 0; f < count; ++f) {
      FingerAdvance& a = fingers[f];
      while (!a.done && a.queries < kMaxSteps) {
        gripper::SetFingerAlongPath(g, f, a.s, &q_a);
        PoseGripper(g, q_a, scratch);
        const double step = FingerStep(model, g, f, X_OG, *scratch, touch, &a);
        if (!a.done) Advance(g.fingers[f], step, &a);
      }
      gripper::SetFingerAlongPath(g, f, a.s, &q_a);
    }
  } else {
    // the synergy: the fingers still closing move on together by the least step
    for (;;) {
      PoseGripper(g, q_a, scratch);
      double step = std::numeric_limits<double>::infinity();
      bool active = false;
      for (int f = 0; f < count; ++f) {
        FingerAdvance& a = fingers[f];
        if (a.done || a.queries >= kMaxSteps) continue;
        step = std::min(step, FingerStep(model, g, f, X_OG, *scratch, touch, &a));
        active = active || !a.done;
      }
      if (!active) break;
      for (int f = 0; f < count; ++f) {
        FingerAdvance& a = fingers[f];
        if (a.done || a.queries >= kMaxSteps) continue;
        Advance(g.fingers[f], step, &a);
        gripper::SetFingerAlongPath(g, f, a.s, &q_a);
      }
    }
  }
  std::vector<int> touched(count, -1);
  for (int f = 0; f < count; ++f) {
    touched[f] = fingers[f].touched;
    if (touched[f] >= 0 && !g.is_contact_link[touched[f]]) {
      out.reason = Rejection::kCollisionGrasp;  // a link that carries no contacts touched
      return out;
    }
  }

  // the contacts of the fingers that touched
  PoseGripper(g, q_a, scratch);
  GraspCandidate candidate;
  candidate.X_OG = X_OG;
  int touching = 0;
  for (int f = 0; f < count; ++f) {
    if (touched[f] < 0) continue;
    const std::size_t before = candidate.contacts.size();
    // the advance stopped within `touch` by a distance bound: the link is that much nearer
    // than (1 + kAdvanceRelativeError) touch
    for (int link : g.fingers[f].contact_links) {
      AddLinkContacts(model, params, g, link, X_OG, scratch->shapes_G,
                      (1.0 + kAdvanceRelativeError) * touch, &candidate);
    }
    if (candidate.contacts.size() > before) ++touching;
  }
  if (touching < std::max(params.hand.min_contacts, 1)) {
    out.reason = Rejection::kTooFewContacts;
    return out;
  }
  candidate.width = ContactSpan(candidate.contacts);
  candidate.q = gripper::JointValuesFromActuated(g.tree(), q_a);
  candidate.q_open = gripper::JointValuesFromActuated(g.tree(), g.q_open);
  out.candidate = std::move(candidate);
  return out;
}

std::optional<GraspCandidate> SampleKinematicHand(const PlannerModel& model,
                                                  const PlanParams& params, std::mt19937_64& rng,
                                                  int draw, RejectionCounts* rejections) {
  GRASP_ASSERT(KinematicOf(model).kind == gripper::GripperKind::kMultiFinger);
  const Eigen::Isometry3d X_OG = SampleHandPose(model, params.hand, rng);
  KinematicScratch scratch;
  KinematicClosing closing = CloseKinematicFingers(model, params, X_OG, &scratch);
  if (!closing.candidate) {
    ++(*rejections)[static_cast<int>(closing.reason)];
    return std::nullopt;
  }
  GraspCandidate& c = *closing.candidate;
  c.draw = draw;
  c.X_OGPregrasp = c.X_OG;
  c.X_OGPregrasp.translation() -= params.collision.standoff * c.X_OG.linear().col(2);
  return std::move(closing.candidate);
}

double FingerPathValue(const gripper::KinematicGripper& gripper, int finger,
                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  int best = -1;
  double travel = 0.0;
  for (int a : gripper.fingers[finger].actuated) {
    const double t = std::abs(gripper.q_closed(a) - gripper.q_open(a));
    if (t > travel) {
      travel = t;
      best = a;
    }
  }
  if (best < 0) return 0.0;
  const int j = gripper.tree().actuated[best];
  return std::clamp((q(j) - gripper.q_open(best)) / (gripper.q_closed(best) - gripper.q_open(best)),
                    0.0, 1.0);
}

}  // namespace grasp::planner
