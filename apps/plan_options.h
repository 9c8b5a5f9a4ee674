#pragma once
/// @file
/// The planning options shared by `grasp plan` (and the database and benchmark commands): the
/// command-line options, the planning config file (YAML, the same keys), and their
/// translation into planner parameters.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>

#include "apps/evaluator_options.h"
#include "apps/json_io.h"
#include "apps/option_parsing.h"
#include "planner/gripper.h"
#include "planner/plan.h"

namespace grasp::apps {

/// The planning options as given (text where the syntax is ours). Defaults here are the ones
/// documented in `--help` and README.md.
struct PlanOptions {
  std::string gripper = "panda";     ///< built-in name or gripper YAML file
  std::string sampler = "auto";      ///< auto, antipodal, multi_finger, contact_set
  int samples = 500;                 ///< sampler draws
  int top = 20;                      ///< grasps kept
  std::string score = "min_radius";  ///< min_radius, volume, epsilon
  std::uint64_t seed = 0;
  int threads = 0;  ///< 0 = every core
  EvaluatorOptions evaluator;  ///< friction, disturbances, offset, directions
  std::string table;  ///< "" or NX,NY,NZ,D
  int approach_angles = 4;
  double opening_margin = 0.01;
  int pad_rays = 5;
  int pad_contacts = 3;
  double pad_tolerance = 0.001;
  double clearance = 0.002;
  double standoff = 0.05;
  double approach_step = 0.004;
  double duplicate_distance = 0.01;
  double rotation_weight = 0.05;
  int set_contacts = 3;
  std::string config;  ///< planning config YAML ("" = none)
};

/// Adds every planning option to `command` (not --mesh or the outputs).
/// @returns the options by config key (the long name without dashes, '-' as '_').
std::map<std::string, CLI::Option*> AddPlanOptions(CLI::App* command, PlanOptions* options);

/// Reads the planning config file `options.config` (when set): a YAML mapping whose keys are
/// the planning options' long names with '_' for '-' (e.g. `mu_disturbance: inf`, `gravity:
/// [0, 0, -0.1]`); an option given on the command line wins over the file.
/// @throws InputError naming the file and key for a missing or malformed file, an unknown key
///         or a value the option rejects.
void ApplyPlanConfig(const std::map<std::string, CLI::Option*>& by_key, const std::string& path);

/// Everything the options turn into.
struct PlanSettings {
  planner::Gripper gripper;
  planner::PlanParams params;  ///< params.eval from `evaluator`
  EvaluatorSettings evaluator;
};

/// Checks the options and loads the gripper.
/// @throws InputError naming the option and value.
PlanSettings ResolvePlanOptions(const PlanOptions& options);

/// The `params` block of a plan: every value the run used (enough to reproduce it).
Json PlanParamsToJson(const PlanOptions& options, const PlanSettings& settings);

/// The options that give a `params` block back (the inverse of PlanParamsToJson): numbers and
/// lists as the text the options read, "inf" where the block says so. A missing key keeps the
/// PlanOptions default; the derived keys (total_offset_wrench, torque_origin, pose_symmetry)
/// and the plan command's mesh and out are ignored; `config` is kept as a name only (its values
/// are already in the block). `where` names the block in messages (e.g. "plan 'x.json':
/// params").
/// @throws InputError naming `where` and the key for a value of the wrong type.
PlanOptions PlanOptionsFromParams(const Json& params, const std::string& where = "params");

}  // namespace grasp::apps
