#include "apps/plan_command.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/command_runner.h"
#include "apps/gripper_config.h"
#include "apps/json_io.h"
#include "apps/plan_output.h"
#include "apps/staged_outputs.h"
#include "evaluator/object_model.h"
#include "geometry/mesh_check.h"
#include "geometry/mesh_io.h"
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
      << plan.stats.collision_free << " collision-free, " << plan.stats.force_closure
      << " force closure) in " << FormatNumber(std::round(plan.stats.seconds * 100) / 100) << " s";
  if (!plan.grasps.empty()) {
    out << "; best " << planner::ToString(params.score) << " " << std::setprecision(4)
        << plan.grasps.front().score;
  }
  return out.str();
}

void Run(PlanCommandOptions& o, std::vector<std::string>* warnings) {
  // options and outputs before any expensive work
  ApplyPlanConfig(o.by_key, o.plan.config);
  const PlanSettings settings = ResolvePlanOptions(o.plan);
  const bool csv = std::filesystem::path(o.out).extension() == ".csv";
  if (!o.out.empty()) {
    CheckOutputPath(o.out, "--out");
    const std::string ext = std::filesystem::path(o.out).extension().string();
    if (ext != ".json" && ext != ".csv") {
      throw InputError("--out '" + o.out + "': the name must end in .json or .csv");
    }
  }
  const geometry::DirectionSet directions =
      BuildDirections(settings.evaluator.directions, "--directions");

  // the object
  CheckInputFile(o.mesh, "mesh file");
  geometry::LoadedMesh loaded = geometry::LoadMesh(o.mesh);
  const geometry::MeshLoadReport report = loaded.report;
  evaluator::ObjectModel object = evaluator::BuildObjectModel(std::move(loaded.mesh), o.mesh);
  const std::string topology = geometry::TopologyWarning(object.topology);
  if (!topology.empty()) warnings->push_back("mesh '" + o.mesh + "': " + topology);
  if (object.r_max > 2.0 && settings.gripper.kind != planner::GripperKind::kMultiFinger) {
    std::ostringstream reach;
    reach << std::setprecision(3) << object.r_max;
    warnings->push_back("mesh '" + o.mesh + "' reaches " + reach.str() +
                        " units from its centroid: lengths are taken as meters (is it in "
                        "millimetres?)");
  }
  const Json mesh_json = MeshToJson(o.mesh, report, object);
  const planner::PlannerModel model(std::move(object), settings.gripper);

  // plan
  planner::PlanRequest request;
  request.params = settings.params;
  request.directions = &directions;
  if (!o.quiet && isatty(STDERR_FILENO)) request.progress = PrintProgress;
  planner::PlanResult plan;
  try {
    plan = planner::Plan(model, request);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (plan.grasps.empty()) {
    warnings->push_back(
        "no force-closure, collision-free grasp was found (try more --samples, "
        "another --gripper or a larger --mu)");
  }

  // the document
  std::string text;
  if (csv) {
    text = PlanToCsv(plan);
  } else {
    PlanDocumentInput input;
    input.version = GRASP_VERSION;
    input.object_name = std::filesystem::path(o.mesh).stem().string();
    input.mesh = mesh_json;
    input.options = &o.plan;
    input.settings = &settings;
    input.params = PlanParamsToJson(o.plan, settings);
    input.params["mesh"] = o.mesh;
    input.params["out"] = o.out.empty() ? Json(nullptr) : Json(o.out);
    const Json doc = PlanDocument(input, plan);
    text = DumpJson(doc);
  }
  WriteTextOutput(o.out, text);
  if (!o.out.empty() && !o.quiet) {
    std::cout << SummaryLine(plan, settings.params) << "\nwrote " << o.out << std::endl;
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
                   "frame O.")
      ->type_name("FILE")
      ->required();
  plan->add_option("--out", o->out,
                   "Write the ranked grasps to FILE.json (the full document) or FILE.csv (one "
                   "row per grasp) instead of JSON on standard output; standard output then "
                   "gets a summary.")
      ->type_name("FILE.json|FILE.csv");
  o->by_key = AddPlanOptions(plan, &o->plan);
  plan->add_flag("--quiet", o->quiet, "No progress bar, warnings or summary.");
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
