#include "io/eval_batch.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "evaluator/disturbance.h"
#include "gripper/collision.h"
#include "io/input_error.h"
#include "io/text_values.h"
#include "io/threads.h"
#include "planner/contact_placement.h"

namespace grasp::io {
namespace {

/// The placement problems of a grasp's contacts: off the surface or with outward normals.
std::vector<std::string> PlacementProblems(const gripper::ObjectCollider& object,
                                           const std::vector<evaluator::Contact>& contacts,
                                           double tolerance, double size) {
  std::vector<std::string> problems;
  const std::vector<planner::ContactPlacement> placements =
      planner::MeasureContactPlacement(object, contacts);
  for (std::size_t i = 0; i < placements.size(); ++i) {
    std::ostringstream problem;
    problem.precision(3);
    if (placements[i].distance > tolerance * size) {
      problem << "contact " << i << " is " << placements[i].distance
              << " from the mesh surface (mesh units; the mesh is " << size
              << " across): are the contacts in the mesh's units?";
    } else if (placements[i].normal_cosine < 0.0) {
      problem << "contact " << i << "'s normal points out of the object ("
              << std::acos(std::clamp(placements[i].normal_cosine, -1.0, 1.0)) * 180.0 / M_PI
              << " degrees from the surface's inward normal); normals point into the object";
    }
    if (!problem.str().empty()) problems.push_back(problem.str());
  }
  return problems;
}

}  // namespace

void CheckBatchSize(std::size_t grasps, const geometry::DirectionSet& directions,
                    const std::string& source, const std::string& advice) {
  const long long radii = static_cast<long long>(grasps) * directions.size();
  if (radii > kMaxBatchRadii) {
    throw InputError(source + ": " + std::to_string(grasps) + " grasps of " +
                     std::to_string(directions.size()) + " directions would write " +
                     std::to_string(radii) + " radii, more than " + std::to_string(kMaxBatchRadii) +
                     " (" + advice + ")");
  }
}

EvalBatchResult EvaluateBatch(const LoadedObject& object, const geometry::DirectionSet& directions,
                              const EvalBatchRequest& request) {
  const evaluator::ObjectModel& model = object.model;
  const evaluator::EvalParams& params = request.params;
  const std::vector<GraspInput>& grasps = request.grasps;
  EvalBatchResult out;

  // contacts off the surface, or with outward normals, are most likely a mistake
  {
    const gripper::ObjectCollider collider(model.mesh);
    const double size =
        (model.mesh.vertices.colwise().maxCoeff() - model.mesh.vertices.colwise().minCoeff())
            .norm();
    for (std::size_t g = 0; g < grasps.size(); ++g) {
      try {
        evaluator::ValidateContacts(grasps[g].contacts, params.friction);
      } catch (const std::invalid_argument&) {
        continue;  // reported with its field when evaluated
      }
      const std::string label = request.many ? "grasp " + std::to_string(g) + ": " : "";
      for (const std::string& problem :
           PlacementProblems(collider, grasps[g].contacts, request.contact_tolerance, size)) {
        if (request.strict) {
          throw InputError(request.source + ": " + label + problem + " (--strict)");
        }
        out.warnings.push_back(label + problem);
      }
    }
  }

  // the disturbance set once, then every grasp
  evaluator::DisturbanceSet set;
  try {
    set = evaluator::BuildDisturbanceSet(model, params.disturbance);
  } catch (const std::invalid_argument& e) {
    throw InputError("--task-region '" + FormatText(params.disturbance.region) + "': " + e.what());
  }
  // what S needs of the object alone, once for every grasp (the same results)
  const std::size_t count = grasps.size();
  const evaluator::DirectionCache cache =
      count > 1 && params.compute_surface &&
              params.surface.algorithm == evaluator::SurfaceAlgorithm::kFast &&
              !evaluator::SurfaceUsesTree(set, params.surface)
          ? evaluator::BuildDirectionCache(set, directions.directions)
          : evaluator::DirectionCache{};
  // grasps in parallel, one workspace per thread; results keep the input order
  out.results.resize(count);
  std::vector<std::exception_ptr> failures(count);
  const int threads = ThreadsToUse(request.threads);
#pragma omp parallel num_threads(threads)
  {
    evaluator::EvalWorkspace workspace;
#pragma omp for schedule(dynamic)
    for (std::ptrdiff_t g = 0; g < static_cast<std::ptrdiff_t>(count); ++g) {
      try {
        evaluator::EvalRequest one;
        one.contacts = grasps[g].contacts;
        one.directions = &directions;
        one.direction_cache = &cache;
        one.params = params;
        out.results[g] = evaluator::Evaluate(model, set, workspace, one);
      } catch (...) {
        failures[g] = std::current_exception();
      }
    }
  }

  // the first failure, naming its grasp
  for (std::size_t g = 0; g < count; ++g) {
    if (!failures[g]) continue;
    try {
      std::rethrow_exception(failures[g]);
    } catch (const std::invalid_argument& e) {
      const std::string where = request.many ? ", grasps[" + std::to_string(g) + "]" : "";
      throw InputError(request.source + where + ": " + e.what());
    }
  }
  return out;
}

}  // namespace grasp::io
