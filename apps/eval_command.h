#pragma once
/// @file
/// `grasp eval`: evaluates one or many grasps of one object and writes JSON and PLY files.

#include <CLI/CLI.hpp>
#include <string>

namespace grasp::apps {

/// The options of `grasp eval` as given on the command line (text where the syntax is ours).
/// Defaults here are the defaults documented in `grasp eval --help` and README.md.
struct EvalOptions {
  std::string mesh;                           ///< object mesh file
  std::string contacts;                       ///< contacts JSON file
  double mu = 0.3;                            ///< contact friction coefficient
  int edges = 8;                              ///< friction-pyramid edges
  std::string mu_disturbance = "1.5";         ///< disturbance friction, number or "inf"
  std::string gravity = "0,0,0";              ///< force at the centroid
  std::string offset_wrench = "0,0,0,0,0,0";  ///< extra wrench, torque about the centroid
  std::string directions = "grid:10";         ///< grid:DEG or geodesic:LEVEL
  std::string task_region = "all";            ///< all, box:..., sphere:..., vertices:...
  std::string algorithm = "fast";             ///< fast, paper or naive
  int buckets = 16;                           ///< paper algorithm: hyperplane orderings
  int threads = 0;                            ///< grasps evaluated in parallel; 0 = all cores
  std::string json_out;                       ///< "" = standard output
  std::string surface_out;                    ///< "" = no surface PLY
  std::string scene_out;                      ///< "" = no scene PLY
  bool quiet = false;                         ///< no warnings on stderr
};

/// Adds the `eval` subcommand with every option to `app`, storing values in `options`.
/// @returns the subcommand.
CLI::App* AddEvalCommand(CLI::App& app, EvalOptions* options);

/// Runs `grasp eval`: prints results and warnings, and one "grasp eval: error: ..." line on
/// failure. Never throws.
/// @returns the exit code: 0 on success (whatever the grasp's status), 2 for bad input, an
///          unwritable output or a problem too large for memory, 1 for an internal error.
int RunEval(const EvalOptions& options);

}  // namespace grasp::apps
