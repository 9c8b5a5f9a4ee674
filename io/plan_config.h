#pragma once
/// @file
/// What planning is told: the gripper and the planner's parameters, from their defaults, a
/// planning config (YAML, the option names as keys) and the command line; and the `params`
/// block that records them.

#include <string>

#include "common/param_field.h"
#include "geometry/sphere_directions.h"
#include "gripper/gripper.h"
#include "io/json.h"
#include "io/object_loader.h"
#include "planner/plan_params.h"

namespace grasp::io {

/// The planning parameters as given: the gripper by name or file, and the planner's params.
struct PlanSetup {
  std::string gripper = "panda";         ///< built-in name or gripper YAML file
  LengthUnit units = LengthUnit::kAuto;  ///< the mesh files' length unit
  planner::PlanParams params;
  std::string config;  ///< the planning config file read ("" = none); not a config key
  /// A scene file (io/scene_file.h): the config's `scene` key (relative to the config's
  /// folder) or `grasp plan --scene`; "" = none. Not an option field: only `grasp plan` reads
  /// a scene.
  std::string scene;

  /// The fields, in the order of the `params` block (common/param_field.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("gripper",
                       "Gripper: a built-in name (generic, panda, hand3, hand4, hand5) or a "
                       "gripper YAML file (configs/grippers/ has examples; docs/grippers.md)")
                 .Placeholder("NAME|FILE.yaml"),
             &gripper);
    a->Visit(FieldInfo("units",
                       "Length unit of the mesh files: m, cm or mm (coordinates are divided by "
                       "1, 100 or 1000, and every output is in meters); auto takes meters and "
                       "refuses a mesh far too large for the gripper, naming the likely unit"),
             &units);
    params.Serialize(a);
  }
};

/// Reads a planning config (YAML): a mapping whose keys are the option fields of PlanSetup
/// (e.g. `samples: 2000`, `mu_disturbance: inf`, `gravity: [0, 0, -0.1]`) and `scene` (a scene
/// file) into `setup`, and sets setup->config. Values the command line gives are applied afterwards
/// and win.
/// @throws InputError naming the file, key and line for a missing or malformed file, an
///         unknown or repeated key, or a value the field rejects.
void ReadPlanConfig(const std::string& path, PlanSetup* setup);

/// Checks that a config read for `command` (e.g. "grasp db build") names no scene: only
/// `grasp plan` reads one.
/// @throws InputError "config 'PATH': scene: only grasp plan reads a scene, not COMMAND".
void CheckNoScene(const PlanSetup& setup, const std::string& command);

/// What a setup resolves to.
struct PlanSettings {
  gripper::Gripper gripper;
  planner::PlanParams params;  ///< validated, with the gripper's choices (ResolvePlanParams)
  geometry::DirectionSet directions;
};

/// Loads the gripper (LoadGripper), validates the params and builds the direction set.
/// @throws InputError for a gripper that does not load, and std::invalid_argument for params
///         the planner rejects (naming the field).
PlanSettings ResolvePlanSetup(const PlanSetup& setup);

/// As ResolvePlanSetup, with a gripper already loaded (setup.gripper then only names it).
/// @throws std::invalid_argument for params the planner rejects (naming the field).
PlanSettings ResolvePlanSetup(const PlanSetup& setup, gripper::Gripper gripper);

/// The `params` block of a plan: every field (with the resolved sampler and pose symmetry of
/// `settings`), then "config" (the file or null).
Json PlanParamsToJson(const PlanSetup& setup, const PlanSettings& settings);

/// The setup a `params` block records (the inverse of PlanParamsToJson): option fields by key,
/// derived and unknown keys ignored, a missing key keeping its default, `scene` (the scene
/// file's path) and `config` read back. `where` names the
/// block in messages (e.g. "plan 'x.json': params").
/// @throws InputError naming the field for a value of the wrong type or out of range.
PlanSetup PlanSetupFromJson(const Json& params, const std::string& where);

/// The run's config for the database: every parameter that changes the grasps (the params
/// block without threads and config), the gripper as YAML, and the program `version` (grasps
/// of two versions never share a run).
Json RunConfigJson(const PlanSetup& setup, const PlanSettings& settings,
                   const std::string& version);

}  // namespace grasp::io
