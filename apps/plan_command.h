#pragma once
/// @file
/// `grasp plan`: samples, collision-checks, evaluates and ranks grasps of one object.

#include <CLI/CLI.hpp>
#include <string>

#include "apps/cli_params.h"

namespace grasp::apps {

/// The options of `grasp plan`.
struct PlanCommandOptions {
  std::string mesh;       ///< object mesh file (meters); "" with a scene (its object's)
  std::string scene;      ///< scene file (io/scene_file.h); "" = the config's, or none
  std::string out;        ///< FILE.json or FILE.csv; "" = JSON on standard output
  std::string config;     ///< planning config YAML ("" = none)
  std::string scene_out;  ///< the object and the grippers at their grasps, PLY ("" = none)
  bool quiet = false;
  bool no_prune = false;  ///< evaluate every collision-free candidate (benchmarks)
  CliParams plan;         ///< io::PlanSetup's fields
};

/// Adds the `plan` subcommand to `app`, storing values in `options`.
CLI::App* AddPlanCommand(CLI::App& app, PlanCommandOptions* options);

/// Runs `grasp plan`. Never throws.
/// @returns 0 on success (also when no grasp was found: then a warning), 2 for bad input or an
///          unwritable output, 1 for an internal error.
int RunPlan(PlanCommandOptions& options);

}  // namespace grasp::apps
