#pragma once
/// @file
/// `grasp gripper check GRIPPER` and `grasp gripper show GRIPPER --out FILE.ply|FILE.html`:
/// what a gripper (built-in or YAML, URDF ones included) holds, and the gripper drawn.

#include <CLI/CLI.hpp>
#include <string>

namespace grasp::apps {

/// The options of `grasp gripper check` and `grasp gripper show`.
struct GripperCommandOptions {
  std::string gripper;          ///< built-in name or gripper YAML
  std::string joints = "open";  ///< show: open, closed or V1,V2,...
  std::string out;              ///< show: FILE.ply or FILE.html
  bool quiet = false;           ///< show: no "wrote" line
};

/// Adds the `gripper` command with its `check` and `show` subcommands to `app`.
/// @returns the check and show subcommands.
std::pair<CLI::App*, CLI::App*> AddGripperCommands(CLI::App& app, GripperCommandOptions* options);

/// Runs `grasp gripper check`. Never throws. @returns 0, 2 for bad input, 1 internal error.
int RunGripperCheck(GripperCommandOptions& options);

/// Runs `grasp gripper show`. Never throws. @returns 0, 2 for bad input, 1 internal error.
int RunGripperShow(GripperCommandOptions& options);

}  // namespace grasp::apps
