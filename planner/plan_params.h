#pragma once
/// @file
/// The parameters of a planning run, each field listed once with its key, help, unit and
/// range (PlanParams::Serialize), their validation, and the choices the planner derives from
/// the gripper (ResolvePlanParams).

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "common/param_field.h"
#include "evaluator/evaluate.h"
#include "gripper/collision.h"
#include "gripper/gripper.h"
#include "planner/pad_patch.h"
#include "planner/pose_distance.h"
#include "planner/robust_score.h"
#include "planner/sampler_params.h"

namespace grasp::planner {

/// Which sampler proposes candidates.
enum class SamplerKind {
  kAuto,         ///< antipodal for a parallel jaw, multi_finger for a hand (ResolvePlanParams)
  kAntipodal,    ///< parallel jaw: antipodal point pairs, pads closed by rays
  kMultiFinger,  ///< hand: approach, roll and depth, fingertips closed along their paths
  kContactSet,   ///< no gripper (and no collision check): k surface points whose normals oppose
};
/// "auto", "antipodal", "multi_finger", "contact_set".
const char* ToString(SamplerKind kind);
/// Every sampler kind, in the order names are listed in messages.
constexpr std::array<SamplerKind, 4> AllValues(SamplerKind) {
  return {SamplerKind::kAuto, SamplerKind::kAntipodal, SamplerKind::kMultiFinger,
          SamplerKind::kContactSet};
}

/// The score grasps are ranked by (larger is better).
enum class ScoreKind {
  kMinRadius,  ///< exact minimum disturbance-force radius (min_radius_exact)
  kVolume,     ///< volume enclosed by S
  kEpsilon,    ///< Ferrari-Canny epsilon of the unit grasp wrench space
};
/// "min_radius", "volume", "epsilon".
const char* ToString(ScoreKind kind);
/// Every score, in the order names are listed in messages.
constexpr std::array<ScoreKind, 3> AllValues(ScoreKind) {
  return {ScoreKind::kMinRadius, ScoreKind::kVolume, ScoreKind::kEpsilon};
}

/// Collision checking.
struct CollisionParams {
  double clearance = 0.002;      ///< m, pads / fingertips backed off from the touch
  double standoff = 0.05;        ///< m, pre-grasp distance the approach starts from, along -z_G
  double approach_step = 0.004;  ///< m, step of the approach check for meshes and hands
  std::optional<gripper::Plane> table;  ///< support plane in O, when given
};

/// Everything a planning run needs besides the model.
struct PlanParams {
  SamplerKind sampler = SamplerKind::kAuto;
  int samples = 500;  ///< sampler draws (each proposes up to approach_angles candidates)
  int top = 20;       ///< grasps kept
  ScoreKind score = ScoreKind::kMinRadius;
  std::uint64_t seed = 0;
  int threads = 0;  ///< OpenMP threads; 0 = every core
  AntipodalParams antipodal;
  HandSamplerParams hand;
  ContactSetParams contact_set;
  CollisionParams collision;
  /// Pose metric of near-duplicates; its symmetry is derived from the gripper and sampler
  /// (ResolvePlanParams).
  PoseDistanceParams distance;
  double duplicate_distance = 0.01;  ///< m (with rotations weighted): closer grasps are merged
  /// kg: the object's weight joins the offset wrench while planning (WeightOffset); 0 = none.
  double mass = 0.0;
  /// Robust scores of the kept grasps (off by default).
  RobustParams robust;
  /// Evaluator parameters (friction, disturbance, offset wrench, surface algorithm, directions).
  /// The compute_* flags are set by the planner: the score only while ranking, everything for
  /// the kept grasps.
  evaluator::EvalParams eval;

  /// The fields, in the order of the `params` block (common/param_field.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("sampler",
                       "Candidate sampler: antipodal (parallel jaw), multi_finger (hand), "
                       "contact_set (no gripper: set_contacts surface points with opposing "
                       "normals, no collision check) or auto (antipodal for a parallel jaw, "
                       "multi_finger for a hand)")
                 .Placeholder("NAME"),
             &sampler);
    a->Visit(FieldInfo("samples",
                       "Sampler draws; an antipodal draw proposes up to approach_angles "
                       "candidates")
                 .In(Range::Between(1, 100000000))
                 .Placeholder("N"),
             &samples);
    a->Visit(FieldInfo("top", "Grasps kept after merging near-duplicates")
                 .In(Range::AtLeast(1))
                 .Placeholder("K"),
             &top);
    a->Visit(FieldInfo("score",
                       "Ranking score: min_radius (exact minimum disturbance-force radius), "
                       "volume (enclosed by S; slow with restricted disturbances on large "
                       "meshes) or epsilon (Ferrari-Canny)"),
             &score);
    a->Visit(FieldInfo("seed", "Random seed; the same seed gives the same grasps for any threads")
                 .In(Range::AtLeast(0))
                 .Placeholder("S"),
             &seed);
    a->Visit(FieldInfo("threads", "OpenMP threads; 0 uses every core")
                 .In(Range::Between(0, 1024))
                 .Placeholder("N"),
             &threads);
    eval.Serialize(a);
    a->Visit(FieldInfo("mass",
                       "Object mass: planning adds its weight along -z of O (the hold trial's "
                       "gravity) to gravity, in units of the gripper's grip force (20 N when it "
                       "has none); 0 = no weight")
                 .In(Range::Between(0.0, 1000.0))
                 .Unit("kg")
                 .Placeholder("KG"),
             &mass);
    a->Visit(FieldInfo("table",
                       "Support plane NX*x + NY*y + NZ*z = D in the object frame; the side the "
                       "normal points away from is solid, and grippers reaching into it are "
                       "rejected")
                 .Placeholder("NX,NY,NZ,D"),
             &collision.table);
    a->Visit(
        FieldInfo("approach_angles", "Antipodal: approach directions tried about each grasp axis")
            .In(Range::Between(1, 360))
            .Placeholder("N"),
        &antipodal.approach_angles);
    a->Visit(FieldInfo("opening_margin",
                       "Antipodal: the jaw approaches opened to the antipodal pair's distance "
                       "plus twice this, at most its maximum opening; inf opens it fully")
                 .In(Range::AtLeast(0.0).OrInfinity())
                 .Unit("m")
                 .Placeholder("M|inf"),
             &antipodal.opening_margin);
    a->Visit(FieldInfo("pad_rays", "Antipodal: rays per side of each pad's ray grid")
                 .In(Range::Between(1, 64))
                 .Placeholder("N"),
             &antipodal.pad_rays);
    a->Visit(FieldInfo("pad_contacts",
                       "Antipodal: point contacts per pad at most (the corners of the pad's "
                       "contact patch, dropping those that lose the least area; the hull grows "
                       "steeply with them)")
                 .In(Range::Between(2, 16))
                 .Placeholder("N"),
             &antipodal.max_pad_contacts);
    a->Visit(FieldInfo("pad_tolerance",
                       "Antipodal: pad hits within this distance of the first touch make the "
                       "contact patch")
                 .In(Range::AtLeast(0.0))
                 .Unit("m")
                 .Placeholder("M"),
             &antipodal.pad_tolerance);
    a->Visit(FieldInfo("contact_model",
                       "How a pad's or face's touched region becomes contacts: patch (one "
                       "compliant soft contact, its pressure from the pad layer pressed as an "
                       "elastic foundation; docs/contact-model.md) or corners (point contacts at "
                       "the region's corners, at most pad_contacts: the rigid-pad limit)")
                 .Placeholder("NAME"),
             &antipodal.pad.model);
    antipodal.pad.material.Serialize(a);
    a->Visit(FieldInfo("max_squeeze_tilt",
                       "Patch model, jaws: when friction cannot hold the couple of the squeeze, "
                       "the object may turn on the compliant pads until their pressures balance; "
                       "grasps turned further than this are rejected; inf skips the check")
                 .In(Range::Between(0.0, M_PI).OrInfinity())
                 .Unit("rad")
                 .Placeholder("RAD|inf"),
             &antipodal.pad.max_tilt);
    a->Visit(FieldInfo("clearance",
                       "Gap the pads or fingertips are backed off from their touch for the "
                       "collision check")
                 .In(Range::AtLeast(0.0))
                 .Unit("m")
                 .Placeholder("M"),
             &collision.clearance);
    a->Visit(
        FieldInfo("standoff", "Pre-grasp distance along -z_G the straight approach starts from")
            .In(Range::AtLeast(0.0))
            .Unit("m")
            .Placeholder("M"),
        &collision.standoff);
    a->Visit(FieldInfo("approach_step",
                       "Step of the approach check for mesh grippers and hands (box grippers "
                       "sweep exactly)")
                 .In(Range::Above(0.0))
                 .Unit("m")
                 .Placeholder("M"),
             &collision.approach_step);
    a->Visit(FieldInfo("duplicate_distance",
                       "Grasps whose poses are closer than this (translation plus "
                       "rotation_weight times the angle) are merged")
                 .In(Range::AtLeast(0.0))
                 .Unit("m")
                 .Placeholder("M"),
             &duplicate_distance);
    a->Visit(FieldInfo("rotation_weight", "Meters per radian of rotation in the pose distance")
                 .In(Range::AtLeast(0.0))
                 .Unit("m/rad")
                 .Placeholder("M"),
             &distance.rotation_weight);
    a->Visit(FieldInfo("pose_symmetry",
                       "Order of the gripper's rotational symmetry about z_G in the pose "
                       "distance (derived: 2 for a parallel jaw planned antipodally, else 1)")
                 .In(Range::AtLeast(1))
                 .Use(FieldUse::kOutput),
             &distance.symmetry);
    a->Visit(FieldInfo("set_contacts", "contact_set sampler: contacts per set")
                 .In(Range::Between(2, 8))
                 .Placeholder("K"),
             &contact_set.contacts);
    robust.Serialize(a);
    // not options (yet): validated only
    a->Visit(FieldInfo("approach_cone",
                       "multi_finger sampler: the approach lies within this angle of the inward "
                       "normal (pi: any)")
                 .Unit("rad")
                 .In(Range::Between(0.0, M_PI))
                 .Use(FieldUse::kInternal),
             &hand.approach_cone);
    a->Visit(FieldInfo("axis_offset",
                       "multi_finger sampler: the approach axis passes within this fraction of "
                       "r_max of the centroid")
                 .In(Range::AtLeast(0.0))
                 .Use(FieldUse::kInternal),
             &hand.axis_offset);
    a->Visit(FieldInfo("min_depth",
                       "multi_finger sampler: shallowest closing-plane depth, as a fraction of the "
                       "object's extent along the approach")
                 .In(Range::Between(0.0, 1.0))
                 .Use(FieldUse::kInternal),
             &hand.min_depth);
    a->Visit(FieldInfo("max_depth",
                       "multi_finger sampler: deepest closing-plane depth, as a fraction of the "
                       "object's extent along the approach")
                 .In(Range::Between(0.0, 1.0))
                 .Use(FieldUse::kInternal),
             &hand.max_depth);
    a->Visit(FieldInfo("min_contacts", "multi_finger sampler: fingertips that must touch")
                 .In(Range::AtLeast(1))
                 .Use(FieldUse::kInternal),
             &hand.min_contacts);
    a->Visit(
        FieldInfo("touch_tolerance", "multi_finger sampler: a fingertip touches at this distance")
            .Unit("m")
            .In(Range::Above(0.0))
            .Use(FieldUse::kInternal),
        &hand.touch_tolerance);
    a->Visit(FieldInfo("max_mean_normal",
                       "contact_set sampler: largest length of the mean of the unit normals")
                 .In(Range::AtLeast(0.0))
                 .Use(FieldUse::kInternal),
             &contact_set.max_mean_normal);
    a->Visit(FieldInfo("min_spacing", "contact_set sampler: contacts at least this far apart")
                 .Unit("m")
                 .In(Range::Above(0.0))
                 .Use(FieldUse::kInternal),
             &contact_set.min_spacing);
  }
};

/// Most candidates one run may propose (samples times the approach angles of the antipodal
/// sampler): the scored ones are kept until the end, about 500 bytes each.
constexpr long long kMaxCandidates = 2000000;

/// Checks every field against its range (ValidateFields), the fields that depend on each other
/// (max_depth >= min_depth; samples x approach_angles <= kMaxCandidates for the antipodal
/// sampler), the table (a unit, finite normal and a finite offset) and the friction
/// (evaluator::ValidateFriction).
/// @throws std::invalid_argument naming the field, e.g. "samples 0: must be between 1 and
///         100000000".
void ValidatePlanParams(const PlanParams& params);

/// `params` with what the gripper decides filled in: an auto sampler becomes antipodal for a
/// parallel jaw and multi_finger for a hand, and distance.symmetry is 2 for a parallel jaw
/// planned antipodally (its fingers swap), else 1.
/// @throws std::invalid_argument for a sampler that does not fit the gripper (antipodal needs a
///         parallel jaw, multi_finger a hand).
PlanParams ResolvePlanParams(const PlanParams& params, const gripper::Gripper& gripper);

/// Gravity's part of the offset wrench for an object of `mass` kg held by `gripper`: its
/// weight along -z of O in units of the gripper's grip force (planner/pad_patch.h's
/// kDefaultGripForce when it has none).
Eigen::Vector3d WeightOffset(double mass, const gripper::Gripper& gripper);

}  // namespace grasp::planner
