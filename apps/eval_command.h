#pragma once
/// @file
/// `grasp eval`: evaluates one or many grasps of one object, given by their contacts or by
/// gripper poses (apps/eval_poses.h), and writes JSON and PLY files.

#include <CLI/CLI.hpp>
#include <string>

#include "apps/cli_params.h"

namespace grasp::apps {

/// The options of `grasp eval` as given on the command line.
struct EvalOptions {
  std::string mesh;         ///< object mesh file
  std::string contacts;     ///< contacts JSON file ("" with --poses)
  std::string poses;        ///< gripper poses file (JSON, ACRONYM HDF5, .npy); "" = contacts
  std::string pose_frame;   ///< "grasp", "acronym" or "" (the file format's own)
  std::string gripper;      ///< with --poses: built-in name or gripper YAML ("" = the config's)
  std::string config;       ///< with --poses: planning config (YAML) for closing and collision
  CliParams eval;           ///< evaluator::EvalParams' fields
  CliParams run;            ///< threads
  std::string json_out;     ///< "" = standard output
  std::string surface_out;  ///< "" = no surface PLY
  std::string scene_out;    ///< "" = no scene PLY
  bool quiet = false;       ///< no warnings on stderr
  bool strict = false;      ///< contacts off the surface are an error, not a warning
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
