#pragma once
/// @file
/// `grasp scene generate`: random tabletop arrangements of a folder of objects, settled in
/// MuJoCo (validate::GenerateTabletops), written as one scene file per object of each.

#include <CLI/CLI.hpp>
#include <string>

#include "apps/cli_params.h"

namespace grasp::apps {

/// The options of `grasp scene generate`.
struct SceneCommandOptions {
  std::string objects;  ///< directory or list file of meshes
  std::string ext = "obj,stl,ply,off";
  std::string units = "auto";
  std::string out;  ///< the folder the scene files go to
  bool quiet = false;
  CliParams tabletop;  ///< validate::TabletopParams's fields
};

/// Adds the `scene` command with its `generate` subcommand to `app`; returns `generate`.
CLI::App* AddSceneCommand(CLI::App& app, SceneCommandOptions* options);

/// Runs `grasp scene generate`. Never throws. @returns 0, 2 for bad input, 1 internal error.
int RunSceneGenerate(SceneCommandOptions& options);

}  // namespace grasp::apps
