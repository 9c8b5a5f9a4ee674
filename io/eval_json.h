#pragma once
/// @file
/// Evaluation results as JSON: the fields of a `grasp eval` result (README.md lists them) and
/// the `metrics` block of a planned grasp, both ways.

#include <string>

#include <Eigen/Core>

#include "evaluator/evaluate.h"
#include "geometry/sphere_directions.h"
#include "io/contacts_file.h"
#include "io/document_reader.h"
#include "io/json.h"

namespace grasp::io {

/// The scores of one evaluation: the fields of a `grasp eval` result from "status" to
/// "centroid", without the surface (non-finite numbers as null).
Json MetricsToJson(const evaluator::EvalResult& result, int num_contacts);

/// The scores MetricsToJson wrote, read back (the surface stays empty); null numbers read as
/// +infinity (a radius where S is open). Missing fields keep EvalResult's defaults.
/// @throws InputError naming the field for a value of the wrong type.
evaluator::EvalResult MetricsFromJson(const DocumentNode& metrics);

/// One result object (every field of EvalResult; README.md lists them). `radius` is the
/// surface radius per direction of `directions` as written (see SurfaceRadius).
Json ResultToJson(const evaluator::EvalResult& result, const GraspInput& grasp,
                  const geometry::DirectionSet& directions, const Eigen::VectorXd& radius);

/// The radius to write per direction: result.surface.radius when it has one entry per
/// direction; zeros when the status says S is zero everywhere (wrench set flat, offset not
/// resistible) and the library left the surface empty; otherwise empty (nothing known).
Eigen::VectorXd SurfaceRadius(const evaluator::EvalResult& result,
                              const geometry::DirectionSet& directions);

}  // namespace grasp::io
