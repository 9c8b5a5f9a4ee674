#include "apps/eval_poses.h"

#include <filesystem>
#include <iostream>
#include <sstream>

#include "gripper/gripper.h"
#include "io/acronym_file.h"
#include "io/input_error.h"
#include "io/json.h"
#include "io/mesh_list.h"
#include "io/object_loader.h"
#include "io/plan_config.h"
#include "io/plan_document.h"
#include "io/pose_file.h"
#include "io/staged_outputs.h"
#include "io/threads.h"
#include "planner/pose_grasps.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

/// A line for a person: how many poses closed, collided and scored.
std::string SummaryLine(const planner::PoseResult& result) {
  const planner::PlanStats& s = result.stats;
  std::ostringstream out;
  out << s.candidates << " poses: " << s.collision_free << " closed without collision, "
      << s.force_closure << " force closure, " << s.scored << " scored";
  return out.str();
}

}  // namespace

void RunEvalPoses(const EvalOptions& o, int threads, std::vector<std::string>* warnings) {
  // options and outputs before any expensive work
  for (const auto& [path, option] :
       {std::pair{&o.surface_out, "--surface-out"}, std::pair{&o.scene_out, "--scene-out"}}) {
    if (!path->empty()) throw io::InputError(std::string(option) + " applies to --contacts only");
  }
  if (o.strict) throw io::InputError("--strict applies to --contacts only");
  if (o.run.Given("contact_tolerance")) {
    throw io::InputError("--contact-tolerance applies to --contacts only");
  }
  io::PlanSetup setup;
  if (!o.config.empty()) io::ReadPlanConfig(o.config, &setup);
  io::CheckNoScene(setup, "grasp eval");
  if (!o.gripper.empty()) setup.gripper = o.gripper;
  o.eval.Apply(&setup.params.eval);
  if (threads >= 0) setup.params.threads = threads;
  const io::PlanSettings settings = io::ResolvePlanSetup(setup);
  for (const std::string& warning : gripper::ModelWarnings(settings.gripper)) {
    warnings->push_back(warning);
  }
  if (!o.json_out.empty()) {
    io::CheckOutputPath(o.json_out, "--json");
    io::CheckNotAnInput(o.json_out, "--json",
                        {{o.mesh, "--mesh"},
                         {o.poses, "--poses"},
                         {o.config, "--config"},
                         {setup.gripper, "--gripper"}});
  }

  // the poses, then the object
  io::PoseFileRequest read;
  read.path = o.poses;
  if (!o.pose_frame.empty()) read.frame = io::PoseFrameFromString(o.pose_frame, "--pose-frame");
  read.tcp_offset = io::AcronymTcpOffset(settings.gripper);
  const io::PoseFile poses = io::ReadPoseFile(read);
  io::ObjectLoadParams load;
  load.meters = true;
  load.units = setup.units;
  io::LoadedObject object = io::LoadObject(o.mesh, load);
  io::CheckObjectUnits(object, settings.gripper);
  for (const std::string& warning : object.warnings) warnings->push_back(warning);
  const io::Json mesh_json = io::MeshToJson(object);
  const planner::PlannerModel model(std::move(object.model), settings.gripper);

  // close, collide, score
  planner::PoseRequest request;
  request.params = settings.params;
  request.params.threads = io::ThreadsToUse(request.params.threads);
  request.directions = &settings.directions;
  request.X_OG = poses.X_OG;
  const planner::PoseResult result = planner::EvaluatePoses(model, request);
  if (result.stats.collision_free == 0) {
    warnings->push_back(
        "no pose closed onto the object without collision (wrong --pose-frame, "
        "--gripper or units?)");
  }

  // the document
  io::PlanDocumentInput input;
  input.version = GRASP_VERSION;
  input.object_name = io::ObjectNameOf(o.mesh);
  input.mesh = mesh_json;
  input.gripper_source = setup.gripper;
  input.gripper = &settings.gripper;
  input.params = io::PlanParamsToJson(setup, settings);
  input.params["mesh"] = o.mesh;
  input.params["out"] = o.json_out.empty() ? io::Json(nullptr) : io::Json(o.json_out);
  io::PoseSource source{o.poses, poses.format, io::ToString(poses.frame), poses.tcp_offset};
  const std::string text = io::DumpJson(io::PoseDocument(input, source, result));
  if (o.json_out.empty()) {
    std::cout << text << std::flush;
    return;
  }
  io::StagedOutputs outputs;
  outputs.Stage(o.json_out, text);
  outputs.Commit();
  if (!o.quiet) std::cout << SummaryLine(result) << "\nwrote " << o.json_out << std::endl;
}

}  // namespace grasp::apps
