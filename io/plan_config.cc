#include "io/plan_config.h"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "io/document_reader.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/params_io.h"
#include "io/yaml.h"

namespace grasp::io {

void ReadPlanConfig(const std::string& path, PlanSetup* setup) {
  const std::string where = "config '" + path + "'";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(where + ": " +
                     (std::filesystem::exists(path, error) ? "not a regular file" : "not found"));
  }
  const YamlDocument yaml = ParseYaml(ReadInputFile(path, where), where);
  const DocumentNode top = yaml.Top(where);
  setup->config = path;
  if (top.IsNull()) return;
  if (!top.IsObject()) throw InputError(where + ": expected a mapping of option: value");
  if (const auto scene = top.Find("scene")) {
    const std::filesystem::path file(scene->String());
    setup->scene =
        file.is_absolute()
            ? file.string()
            : (std::filesystem::path(path).parent_path() / file).lexically_normal().string();
    Json rest = yaml.root;
    rest.erase("scene");
    ReadParams(DocumentNode(rest, where, &yaml.source), setup, UnknownKeys::kReject);
    return;
  }
  ReadParams(top, setup, UnknownKeys::kReject);
}

void CheckNoScene(const PlanSetup& setup, const std::string& command) {
  if (setup.scene.empty()) return;
  throw InputError("config '" + setup.config + "': scene: only grasp plan reads a scene, not " +
                   command);
}

PlanSettings ResolvePlanSetup(const PlanSetup& setup) {
  return ResolvePlanSetup(setup, LoadGripper(setup.gripper));
}

PlanSettings ResolvePlanSetup(const PlanSetup& setup, gripper::Gripper gripper) {
  PlanSettings settings;
  settings.gripper = std::move(gripper);
  planner::ValidatePlanParams(setup.params);
  settings.params = planner::ResolvePlanParams(setup.params, settings.gripper);
  settings.directions = geometry::BuildDirectionSet(settings.params.eval.directions);
  return settings;
}

Json PlanParamsToJson(const PlanSetup& setup, const PlanSettings& settings) {
  PlanSetup resolved = setup;
  resolved.params = settings.params;
  Json params = ParamsToJson(resolved);
  params["config"] = setup.config.empty() ? Json(nullptr) : Json(setup.config);
  if (!setup.scene.empty()) params["scene"] = setup.scene;
  return params;
}

PlanSetup PlanSetupFromJson(const Json& params, const std::string& where) {
  PlanSetup setup;
  const DocumentNode node(params, where);
  if (!node.IsObject()) throw InputError(where + ": expected an object");
  ReadParams(node, &setup, UnknownKeys::kIgnore);
  if (const auto config = node.Find("config"); config && !config->IsNull()) {
    setup.config = config->String();
  }
  if (const auto scene = node.Find("scene"); scene && !scene->IsNull()) {
    setup.scene = scene->String();
  }
  return setup;
}

Json RunConfigJson(const PlanSetup& setup, const PlanSettings& settings,
                   const std::string& version) {
  Json params = PlanParamsToJson(setup, settings);
  // the grasps do not depend on these
  params.erase("threads");
  params.erase("config");
  Json config;
  config["params"] = params;
  config["gripper"] = GripperToYaml(settings.gripper);
  config["version"] = version;
  return config;
}

}  // namespace grasp::io
