#pragma once
/// @file
/// One grasp evaluation, end to end: UGWS, force closure, epsilon, GWS volume, offset, the
/// disturbance-force surface S and its scores.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "evaluator/contact.h"
#include "evaluator/disturbance.h"
#include "evaluator/exact_scores.h"
#include "evaluator/object_model.h"
#include "evaluator/surface.h"
#include "evaluator/wrench_hull.h"
#include "geometry/sphere_directions.h"

namespace grasp::evaluator {

/// Evaluation parameters (plain values; the apps turn options into these).
struct EvalParams {
  FrictionParams friction;        ///< mu 0.3, 8 edges
  DisturbanceParams disturbance;  ///< mu_d 1.5, all vertices
  SurfaceParams surface;          ///< fast algorithm
  /// Force acting on the object at its centroid (its weight), in units of the total grip
  /// normal force.
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  /// A further wrench acting on the object, [force; torque about R = model.p_OR], added to
  /// `gravity`: force in units of the total grip normal force, torque in those units times
  /// mesh length units.
  Vector6d offset_wrench = Vector6d::Zero();
  /// The directions S is tabulated on when the request brings no direction set.
  geometry::DirectionSpec directions;
  bool compute_surface = true;     ///< S on the direction set (min_radius, quadrature volume)
  bool compute_exact = true;       ///< exact minimum radius
  bool compute_volume = true;      ///< enclosed volume (exact when unrestricted)
  bool compute_gws_volume = true;  ///< 6-D volume of P

  /// The wrench the grasp must resist: offset_wrench plus gravity at the centroid.
  Vector6d total_offset_wrench() const {
    Vector6d w = offset_wrench;
    w.head<3>() += gravity;
    return w;
  }

  /// The fields, in the order of the `params` block (common/param_field.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    friction.Serialize(a);
    a->Visit(FieldInfo("mu_disturbance",
                       "Disturbance friction coefficient mu_d: a force may push at a vertex along "
                       "u when u is within atan(mu_d) of one of the vertex's inward cone axes; "
                       "inf makes every vertex eligible for every direction")
                 .In(Range::AtLeast(0.0).OrInfinity())
                 .Placeholder("X|inf"),
             &disturbance.mu_d);
    a->Visit(FieldInfo("gravity",
                       "Force acting on the object at its centroid (e.g. its weight 0,0,-0.1), in "
                       "units of the total grip normal force")
                 .Placeholder("FX,FY,FZ"),
             &gravity);
    a->Visit(FieldInfo("offset_wrench",
                       "Further wrench acting on the object, added to gravity: force in units of "
                       "the total grip normal force, torque about the centroid in those units "
                       "times mesh length units")
                 .Placeholder("FX,FY,FZ,TX,TY,TZ"),
             &offset_wrench);
    a->Derived("total_offset_wrench", total_offset_wrench());
    a->Derived("torque_origin", std::string("centroid"));
    a->Visit(FieldInfo("directions",
                       "Directions S is computed on. grid:DEG: polar angles DEG, 2 DEG, ... < 180 "
                       "times azimuths 0, DEG, ... < 360, plus both poles (DEG must divide 180; "
                       "grid:10 gives 614). geodesic:LEVEL: icosahedron subdivided LEVEL (0..8) "
                       "times, 10*4^LEVEL+2 directions")
                 .Placeholder("grid:DEG|geodesic:LEVEL"),
             &directions);
    a->Visit(FieldInfo("task_region",
                       "Where disturbances may push: the mesh vertices inside the region (in O, "
                       "mesh units). all, box:X0,Y0,Z0,X1,Y1,Z1 (corners), sphere:X,Y,Z,R or "
                       "vertices:I,J,... (0-based mesh vertex indices after loading). An empty "
                       "region is an error")
                 .Placeholder("SPEC"),
             &disturbance.region);
    a->Visit(FieldInfo("algorithm",
                       "Surface algorithm: fast (support functions), paper (the paper's "
                       "Algorithm 1) or naive (every hyperplane); all give the same S"),
             &surface.algorithm);
    a->Visit(FieldInfo("buckets",
                       "paper algorithm only: number N of sorted hyperplane orderings (0 = no "
                       "sorting)")
                 .In(Range::AtLeast(0))
                 .Placeholder("N"),
             &surface.buckets);
  }
};

/// One grasp: its contacts (in O) and the directions to tabulate S on.
struct EvalRequest {
  std::vector<Contact> contacts;
  /// The directions of S; when null (and compute_surface), built from params.directions for
  /// this call (pass a prebuilt set when evaluating many grasps).
  const geometry::DirectionSet* directions = nullptr;
  /// The contacts' primitive wrenches about model.p_OR with params.friction
  /// (ComputePrimitiveWrenches), when the caller already has them; computed here when null.
  const Wrenches* wrenches = nullptr;
  /// The direction cache of the object's disturbance set and `directions`
  /// (BuildDirectionCache), when the caller evaluates many grasps of one object whose set the
  /// tree search does not serve (SurfaceUsesTree): the same results, without scanning every
  /// point per direction. Null: the tree search, or the scan.
  const DirectionCache* direction_cache = nullptr;
  /// With compute_volume and compute_surface under cones: stop after the hull when the
  /// quadrature volume of S over this cache's points (BuildProbeCache of the same set and
  /// directions: an upper bound on the volume) is below `volume_cutoff` (EvalResult::
  /// below_cutoff; the surface and volume are then not computed). Null: no cutoff.
  const DirectionCache* volume_probes = nullptr;
  double volume_cutoff = 0.0;
  EvalParams params;
};

/// Why the evaluation stopped where it did. Not errors: a grasp that cannot hold is a result.
enum class EvalStatus {
  kOk,                   ///< everything requested was computed
  kWrenchSetFlat,        ///< wrenches span < 6 dimensions: no force closure, nothing resistible
  kHullFailed,           ///< Qhull failed otherwise (see message)
  kOffsetNotResistible,  ///< some shifted offset <= 0: S is zero everywhere
};

/// Text for a status: "ok", "wrench_set_flat", "hull_failed", "offset_not_resistible".
const char* ToString(EvalStatus status);

/// How `volume` was obtained.
enum class VolumeMethod { kNone, kExact, kQuadrature };
/// "none", "exact", "quadrature".
const char* ToString(VolumeMethod method);

/// Everything one evaluation produces. Radii are in units of the total grip normal force.
struct EvalResult {
  EvalStatus status = EvalStatus::kHullFailed;
  std::string message;             ///< detail for non-ok statuses
  bool force_closure = false;      ///< origin strictly inside P
  bool offset_resistible = false;  ///< -offset strictly inside P (paper section IV-A)
  /// The volume's upper bound was below EvalRequest::volume_cutoff: S and the volume were not
  /// computed (the surface is empty, the volume 0).
  bool below_cutoff = false;
  int num_hyperplanes = 0;         ///< merged facets of P
  double epsilon = 0.0;            ///< min_k beta_k, torques scaled by torque_scale (L1 metric)
  double torque_scale = 0.0;       ///< 1 / r_max used for epsilon and the hull
  double gws_volume = 0.0;         ///< 6-D volume of P, torques scaled by torque_scale
  double min_radius = 0.0;         ///< min of S over the direction set (inf when none eligible)
  double min_radius_exact = 0.0;   ///< exact min over all directions (math note 3.1)
  Eigen::Vector3d worst_direction = Eigen::Vector3d::Zero();  ///< minimising u, in O
  int worst_vertex = -1;  ///< mesh vertex of the exact minimum (-1 when none)
  bool closed = false;    ///< S is defined for every direction of the set
  double volume = 0.0;    ///< enclosed by S (0 when method is none)
  VolumeMethod volume_method = VolumeMethod::kNone;
  int num_directions = 0;  ///< directions S was tabulated on
  int num_vertices = 0;    ///< disturbance points (vertices in the task region)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< torque origin R, in O
  Surface surface;                                     ///< S per direction (radius +inf where open)
};

/// Wall time spent per stage, summed over the evaluations that used a workspace (seconds).
struct EvalTimings {
  double hull = 0.0;    ///< primitive wrenches, the 6-D hull, force closure and offset
  double scores = 0.0;  ///< S, the exact minimum and the volume
};

/// Per-thread scratch.
struct EvalWorkspace {
  SurfaceWorkspace surface;
  EvalTimings timings;  ///< diagnostics only; Evaluate adds to it
};

/// Evaluates one grasp of the object. Thread-safe for distinct workspaces.
/// @throws std::invalid_argument for invalid contacts, friction or disturbance parameters, a
///         field out of its range (ValidateFields), a direction spec the library rejects, or
///         wrenches of the wrong shape (messages name the field).
EvalResult Evaluate(const ObjectModel& model, EvalWorkspace& workspace, const EvalRequest& request);

/// Builds the disturbance set once and evaluates many grasps with it (same model and params).
EvalResult Evaluate(const ObjectModel& model, const DisturbanceSet& set, EvalWorkspace& workspace,
                    const EvalRequest& request);

}  // namespace grasp::evaluator
