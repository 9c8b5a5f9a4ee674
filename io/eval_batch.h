#pragma once
/// @file
/// Evaluating a batch of grasps of one object as `grasp eval` does: the contacts checked
/// against the mesh, the disturbance set built once, the grasps in parallel.

#include <string>
#include <vector>

#include "evaluator/evaluate.h"
#include "geometry/sphere_directions.h"
#include "io/contacts_file.h"
#include "io/object_loader.h"

namespace grasp::io {

/// A batch of grasps of one object with one parameter set.
struct EvalBatchRequest {
  std::vector<GraspInput> grasps;  ///< contacts in O, inward normals
  evaluator::EvalParams params;    ///< validated by the caller (ValidateFields)
  /// A contact farther than this from the mesh surface, as a fraction of the mesh's
  /// bounding-box diagonal, or with a normal pointing out of the object, is warned about.
  double contact_tolerance = 0.01;
  bool strict = false;  ///< such contacts are errors instead
  int threads = 0;      ///< OpenMP threads; 0 = every core
  /// Names the grasps in messages, e.g. "contacts file 'x.json'".
  std::string source = "contacts";
  /// Several grasps: warnings start "grasp G: " and errors name ", grasps[G]".
  bool many = false;
};

/// What a batch produces.
struct EvalBatchResult {
  std::vector<evaluator::EvalResult> results;  ///< one per grasp, in input order
  std::vector<std::string> warnings;           ///< contact placement, one line each
};

/// Most radii a batch gives (grasps times directions; each costs about 60 bytes of JSON).
constexpr long long kMaxBatchRadii = 5000000;

/// Checks that `grasps` grasps on `directions` stay within kMaxBatchRadii radii.
/// @throws InputError "SOURCE: G grasps of D directions would write R radii, more than
///         5000000 (ADVICE)".
void CheckBatchSize(std::size_t grasps, const geometry::DirectionSet& directions,
                    const std::string& source, const std::string& advice);

/// Evaluates every grasp of `request` on `directions`: checks the contacts' placement on the
/// mesh, builds the disturbance set once and evaluates the grasps in parallel (one workspace
/// per thread). The results do not depend on the thread count. Thread-safe.
/// @throws InputError "SOURCE[, grasps[G]]: ..." for invalid contacts, a misplaced contact with
///         `strict`, or a task region the disturbance set rejects ("--task-region 'R': ...").
EvalBatchResult EvaluateBatch(const LoadedObject& object, const geometry::DirectionSet& directions,
                              const EvalBatchRequest& request);

}  // namespace grasp::io
