#include "apps/plan_command.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/command_runner.h"
#include "gripper/gripper.h"
#include "io/input_error.h"
#include "io/mesh_list.h"
#include "io/object_loader.h"
#include "io/plan_config.h"
#include "io/plan_csv.h"
#include "io/plan_document.h"
#include "io/ply_writer.h"
#include "io/scene_file.h"
#include "io/staged_outputs.h"
#include "io/threads.h"
#include "planner/planner_model.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

constexpr const char* kCommand = "grasp plan";

/// A progress bar on stderr: "grasp plan: [#####.....] 50% 250/500 draws".
void PrintProgress(long done, long total) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
  std::string bar(filled, '#');
  bar.append(kWidth - filled, '.');
  std::cerr << "\r" << kCommand << ": [" << bar << "] " << (total ? 100 * done / total : 100)
            << "% " << done << "/" << total << " draws" << std::flush;
  // the last call comes before the kept grasps' full evaluation, which can take a while
  if (done == total)
    std::cerr << "\n" << kCommand << ": evaluating the kept grasps in full" << std::endl;
}

/// A line for a person: grasps found and the best score.
std::string SummaryLine(const planner::PlanResult& plan, const planner::PlanParams& params) {
  std::ostringstream out;
  out << plan.grasps.size() << " grasps from " << plan.stats.candidates << " candidates ("
      << plan.stats.collision_free << " collision-free, ";
  // pruned candidates skipped the force-closure test: their count depends on the threads
  if (plan.stats.pruned > 0) out << plan.stats.pruned << " pruned, ";
  out << plan.stats.force_closure << " force closure) in "
      << FormatNumber(std::round(plan.stats.seconds * 100) / 100) << " s";
  if (!plan.grasps.empty()) {
    out << "; best " << planner::ToString(params.score) << " " << std::setprecision(4)
        << plan.grasps.front().score;
  }
  return out.str();
}

/// The setup's scene, if any, applied to it: the object's mesh (into `mesh_path`) and units, and
/// the support plane as the table.
/// @throws io::InputError for --mesh beside a scene, units or a table that conflict with the
///         scene's, or no mesh at all.
std::optional<io::SceneFile> ApplyScene(const std::string& mesh, io::PlanSetup* setup,
                                        std::string* mesh_path) {
  if (setup->scene.empty()) {
    if (mesh.empty()) throw io::InputError("--mesh is required (or --scene)");
    return std::nullopt;
  }
  io::SceneFile scene = io::ReadSceneFile(setup->scene);
  if (!mesh.empty()) {
    throw io::InputError("--mesh and a scene's object are both given: the scene names the mesh");
  }
  *mesh_path = scene.object_mesh;
  io::ApplySceneToSetup(scene, setup);
  return scene;
}

void Run(PlanCommandOptions& o, std::vector<std::string>* warnings) {
  // options and outputs before any expensive work
  io::PlanSetup setup;
  if (!o.config.empty()) io::ReadPlanConfig(o.config, &setup);
  o.plan.Apply(&setup);
  if (!o.scene.empty()) setup.scene = o.scene;
  std::string mesh_path = o.mesh;
  const std::optional<io::SceneFile> scene = ApplyScene(o.mesh, &setup, &mesh_path);
  const io::PlanSettings settings = io::ResolvePlanSetup(setup);
  for (const std::string& warning : gripper::ModelWarnings(settings.gripper)) {
    warnings->push_back(warning);
  }
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (!o.out.empty()) {
    io::CheckOutputPath(o.out, "--out");
    io::CheckNotAnInput(o.out, "--out",
                        {{mesh_path, "--mesh"},
                         {o.config, "--config"},
                         {setup.gripper, "--gripper"},
                         {setup.scene, "--scene"}});
    if (ext != ".json" && ext != ".csv") {
      throw io::InputError("--out '" + o.out + "': the name must end in .json or .csv");
    }
  }
  if (!o.scene_out.empty()) {
    io::CheckOutputPath(o.scene_out, "--scene-out");
    io::CheckNotAnInput(o.scene_out, "--scene-out",
                        {{mesh_path, "--mesh"},
                         {o.config, "--config"},
                         {setup.gripper, "--gripper"},
                         {setup.scene, "--scene"}});
    std::error_code error;
    if (!o.out.empty() && std::filesystem::weakly_canonical(o.out, error) ==
                              std::filesystem::weakly_canonical(o.scene_out, error)) {
      throw io::InputError("output file '" + o.out + "' is named by two options");
    }
  }

  // the object
  io::ObjectLoadParams load;
  load.meters = true;
  load.units = setup.units;
  io::LoadedObject object = io::LoadObject(mesh_path, load);
  if (settings.params.sampler != planner::SamplerKind::kContactSet) {
    io::CheckObjectUnits(object, settings.gripper);
  }
  for (const std::string& warning : object.warnings) warnings->push_back(warning);
  std::vector<geometry::TriangleMesh> obstacles_O;
  if (scene) obstacles_O = io::ObstaclesInO(*scene);
  const io::Json mesh_json = io::MeshToJson(object);
  const planner::PlannerModel model(std::move(object.model), settings.gripper, obstacles_O);
  if (scene) {
    for (std::string& warning : io::SceneWarnings(*scene, model)) {
      warnings->push_back(std::move(warning));
    }
  }

  // plan
  planner::PlanRequest request;
  request.params = settings.params;
  request.params.threads = io::ThreadsToUse(request.params.threads);
  request.directions = &settings.directions;
  request.prune = !o.no_prune;
  if (!o.quiet && isatty(STDERR_FILENO)) request.progress = PrintProgress;
  const planner::PlanResult plan = planner::Plan(model, request);
  if (plan.grasps.empty()) {
    warnings->push_back(
        "no force-closure, collision-free grasp was found (try more --samples, "
        "another --gripper or a larger --mu)");
  }

  // the document
  std::string text;
  if (ext == ".csv") {
    text = io::PlanToCsv(plan, &settings.gripper);
  } else {
    io::PlanDocumentInput input;
    input.version = GRASP_VERSION;
    input.object_name = io::ObjectNameOf(mesh_path);
    input.mesh = mesh_json;
    input.gripper_source = setup.gripper;
    input.gripper = &settings.gripper;
    input.params = io::PlanParamsToJson(setup, settings);
    input.params["mesh"] = mesh_path;
    input.params["out"] = o.out.empty() ? io::Json(nullptr) : io::Json(o.out);
    io::Json doc = io::PlanDocument(input, plan);
    if (scene) io::AddSceneToPlan(*scene, model, settings.params.collision, plan, &doc);
    text = io::DumpJson(doc);
  }
  // the scene and the document written together, or neither
  io::StagedOutputs outputs;
  if (!o.scene_out.empty()) {
    std::ostringstream ply;
    io::WritePlanScenePly(ply, model.object().mesh, model.gripper(), plan.grasps);
    outputs.Stage(o.scene_out, ply.str());
  }
  if (!o.out.empty()) outputs.Stage(o.out, text);
  outputs.Commit();
  if (o.out.empty()) std::cout << text << std::flush;
  if (!o.out.empty() && !o.quiet) {
    std::cout << SummaryLine(plan, settings.params) << "\nwrote " << o.out
              << (o.scene_out.empty() ? "" : ", " + o.scene_out) << std::endl;
  }
}

}  // namespace

CLI::App* AddPlanCommand(CLI::App& app, PlanCommandOptions* o) {
  CLI::App* plan = app.add_subcommand(
      "plan",
      "Plan grasps of an object: sample candidates, reject gripper poses that collide, score the "
      "rest by disturbance-force rejection and keep the best distinct ones, ranked.");
  plan->add_option("--mesh", o->mesh,
                   "Object mesh (OBJ, STL, PLY, OFF, ...), in meters; its frame is the object "
                   "frame O. Required unless a scene names it.")
      ->type_name("FILE");
  plan->add_option("--scene", o->scene,
                   "A scene (YAML: the object placed in W, obstacles, a support plane; "
                   "docs/formats/scene.md): every gripper pose is also checked against its "
                   "obstacles and support, and the document adds X_WO, each grasp's X_WG and "
                   "clearance. Also the config's 'scene' key.")
      ->type_name("FILE.yaml");
  plan->add_option("--out", o->out,
                   "Write the ranked grasps to FILE.json (the full document) or FILE.csv (one "
                   "row per grasp) instead of JSON on standard output; standard output then "
                   "gets a summary.")
      ->type_name("FILE.json|FILE.csv");
  o->plan.Add(plan, io::PlanSetup{});
  plan->add_option("--config", o->config,
                   "Planning config (YAML): the options above by long name with '_' for '-', "
                   "e.g. 'samples: 2000' or 'gravity: [0, 0, -0.1]'. Options on the command "
                   "line win.")
      ->type_name("FILE.yaml");
  plan->add_option("--scene-out", o->scene_out,
                   "Write the object (grey) and the kept grasps' grippers drawn in place (closed "
                   "onto their contacts, one colour per rank) as an ascii PLY in O, for MeshLab "
                   "or Blender.")
      ->type_name("FILE.ply");
  plan->add_flag("--quiet", o->quiet, "No progress bar, warnings or summary.");
  plan->add_flag("--no-prune", o->no_prune,
                 "Evaluate every collision-free candidate. By default a candidate whose cheap "
                 "bound on the score (min_radius, epsilon) cannot enter the current top K skips "
                 "the hull; the kept grasps are the same either way, only stats differ.");
  plan->footer(
      "The output is written to a temporary file and renamed into place only when the run "
      "succeeded.\n"
      "Exit codes: 0 success (also when no grasp was found: a warning says so), 2 bad input or "
      "option, 1 internal error.\n"
      "Example: grasp plan --mesh data/can.obj --gripper panda --samples 300 --top 10 --out "
      "can_grasps.json");
  return plan;
}

int RunPlan(PlanCommandOptions& options) {
  return RunCommand(
      kCommand, options.quiet, [&](std::vector<std::string>* warnings) { Run(options, warnings); },
      "fewer --samples or --edges?");
}

}  // namespace grasp::apps
