#pragma once
/// @file
/// A grasp's scores (database::GraspScores) from its evaluation, and as JSON.

#include "database/grasp_scores.h"
#include "evaluator/evaluate.h"
#include "io/json.h"

namespace grasp::io {

/// The scores of a full evaluation.
database::GraspScores ScoresOf(const evaluator::EvalResult& result);

/// The scores as a JSON object, in GraspScores::ForEach order (non-finite numbers as null).
Json ScoresToJson(const database::GraspScores& scores);

}  // namespace grasp::io
