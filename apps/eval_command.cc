#include "apps/eval_command.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "apps/command_runner.h"
#include "apps/eval_poses.h"
#include "evaluator/disturbance.h"
#include "evaluator/evaluate.h"
#include "geometry/sphere_directions.h"
#include "io/contacts_file.h"
#include "io/eval_batch.h"
#include "io/eval_json.h"
#include "io/input_error.h"
#include "io/object_loader.h"
#include "io/params_io.h"
#include "io/ply_writer.h"
#include "io/staged_outputs.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

constexpr const char* kCommand = "grasp eval";
constexpr double kInfinity = std::numeric_limits<double>::infinity();

using io::InputError;
using io::Json;

/// The options of the run itself (not evaluator parameters).
struct EvalRunParams {
  int threads = 0;
  double contact_tolerance = 0.01;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(
        FieldInfo(
            "threads",
            "Grasps of a grasps file (or poses) evaluated in parallel (OpenMP, one workspace per "
            "thread); 0 uses every core. The output does not depend on it")
            .In(Range::Between(0, 1024))
            .Placeholder("N"),
        &threads);
    a->Visit(FieldInfo("contact_tolerance",
                       "A contact farther than this from the mesh surface, as a fraction of the "
                       "mesh's bounding-box diagonal, is warned about (an error with --strict), "
                       "as is a normal pointing out of the object (--contacts only)")
                 .In(Range::Above(0.0))
                 .Placeholder("F"),
             &contact_tolerance);
  }
};

/// `path` for grasp `index` of `count`: unchanged for one grasp, else "stem_INDEX.ext".
std::string IndexedPath(const std::string& path, std::size_t index, std::size_t count) {
  if (path.empty() || count <= 1) return path;
  const std::filesystem::path p(path);
  const std::string name = p.stem().string() + "_" + std::to_string(index) + p.extension().string();
  return (p.parent_path() / name).string();
}

/// The `params` block: every value the run used.
Json ParamsToJson(const EvalOptions& o, const evaluator::EvalParams& params, int threads,
                  int num_directions, const std::string& contact_model) {
  Json block;
  block["mesh"] = o.mesh;
  block["contacts"] = o.contacts;
  block["contact_model"] = contact_model;
  const Json fields = io::ParamsToJson(params);
  for (const auto& [key, value] : fields.items()) block[key] = value;
  block["num_directions"] = num_directions;
  block["threads"] = threads;
  block["strict"] = o.strict;
  block["json"] = o.json_out.empty() ? Json(nullptr) : Json(o.json_out);
  block["surface_out"] = o.surface_out.empty() ? Json(nullptr) : Json(o.surface_out);
  block["scene_out"] = o.scene_out.empty() ? Json(nullptr) : Json(o.scene_out);
  return block;
}

/// The surface PLY of one result; warns (prefixed with `label`) when S is open or degenerate.
std::string SurfacePlyText(const evaluator::EvalResult& result,
                           const geometry::DirectionSet& directions, const Eigen::VectorXd& radius,
                           const std::string& path, const std::string& label,
                           std::vector<std::string>* warnings) {
  std::ostringstream ply;
  if (radius.size() != directions.size()) {
    io::WriteSurfacePly(ply, directions, Eigen::VectorXd::Constant(directions.size(), kInfinity));
    warnings->push_back(label + "status " + evaluator::ToString(result.status) +
                        ": no surface was computed; '" + path + "' is empty");
    return ply.str();
  }
  const io::SurfacePlyStats stats = io::WriteSurfacePly(ply, directions, radius);
  if (stats.open_directions > 0) {
    warnings->push_back(label + "S is open: " + std::to_string(stats.open_directions) + " of " +
                        std::to_string(directions.size()) +
                        " directions have no eligible vertex; the " +
                        std::to_string(stats.omitted_faces) +
                        " faces touching them are omitted from '" + path + "'");
  }
  if (result.status != evaluator::EvalStatus::kOk) {
    warnings->push_back(label + "status " + evaluator::ToString(result.status) +
                        ": S is zero everywhere; '" + path + "' is degenerate");
  }
  return ply.str();
}

/// One line of the main scores of a result, for a person.
std::string SummaryLine(const evaluator::EvalResult& r, const std::string& directions) {
  std::ostringstream out;
  out.precision(4);
  out << evaluator::ToString(r.status) << ", " << (r.force_closure ? "" : "no ")
      << "force closure, " << r.num_hyperplanes << " hyperplanes, epsilon " << r.epsilon;
  if (r.status == evaluator::EvalStatus::kOk) {
    out << ", min radius " << r.min_radius_exact << " exact (" << r.min_radius << " on "
        << directions << "), volume ";
    if (r.volume_method == evaluator::VolumeMethod::kNone) {
      out << "none (S is open)";
    } else {
      out << r.volume << " (" << evaluator::ToString(r.volume_method) << ")";
    }
  }
  return out.str();
}

/// The output files of a contacts run: writable, not an input, not named twice.
/// @throws InputError naming the option.
void CheckOutputs(const EvalOptions& o) {
  const std::vector<std::pair<std::string, std::string>> inputs = {{o.mesh, "--mesh"},
                                                                   {o.contacts, "--contacts"}};
  const std::pair<const std::string*, const char*> files[] = {
      {&o.json_out, "--json"}, {&o.surface_out, "--surface-out"}, {&o.scene_out, "--scene-out"}};
  for (const auto& [path, option] : files) {
    if (path->empty()) continue;
    io::CheckOutputPath(*path, option);
    io::CheckNotAnInput(*path, option, inputs);
  }
  {
    std::vector<std::string> outputs;
    for (const std::string* path : {&o.json_out, &o.surface_out, &o.scene_out}) {
      if (path->empty()) continue;
      for (const std::string& other : outputs) {
        std::error_code error;
        if (std::filesystem::weakly_canonical(*path, error) ==
            std::filesystem::weakly_canonical(other, error)) {
          throw InputError("output file '" + *path + "' is named by two options");
        }
      }
      outputs.push_back(*path);
    }
  }
}

/// The run itself; errors propagate as exceptions, warnings are collected.
void Run(const EvalOptions& o, std::vector<std::string>* warnings) {
  // options, then output paths, before any expensive work
  evaluator::EvalParams params;
  o.eval.Apply(&params);
  ValidateFields(params);
  EvalRunParams run;
  o.run.Apply(&run);
  if (!o.poses.empty()) {
    RunEvalPoses(o, o.run.Given("threads") ? run.threads : -1, warnings);
    return;
  }
  if (o.contacts.empty()) throw InputError("one of --contacts and --poses is required");
  CheckOutputs(o);
  const geometry::DirectionSet directions = geometry::BuildDirectionSet(params.directions);

  // inputs
  const io::ContactsFile contacts = io::ReadContactsFile(o.contacts);
  io::CheckBatchSize(contacts.grasps.size(), directions, "contacts file '" + o.contacts + "'",
                     "split the file, or use coarser --directions");
  const io::LoadedObject object = io::LoadObject(o.mesh);
  const evaluator::ObjectModel& model = object.model;
  for (const std::string& warning : object.warnings) warnings->push_back(warning);

  // the contacts checked, the disturbance set built once, the grasps in parallel
  io::EvalBatchRequest batch;
  batch.grasps = contacts.grasps;
  batch.params = params;
  batch.contact_tolerance = run.contact_tolerance;
  batch.strict = o.strict;
  batch.threads = run.threads;
  batch.source = "contacts file '" + o.contacts + "'";
  batch.many = contacts.many;
  io::EvalBatchResult evaluation = io::EvaluateBatch(object, directions, batch);
  for (std::string& warning : evaluation.warnings) warnings->push_back(std::move(warning));
  const std::vector<evaluator::EvalResult>& evaluated = evaluation.results;
  const std::size_t count = contacts.grasps.size();

  io::StagedOutputs outputs;
  Json results = Json::array();
  for (std::size_t g = 0; g < count; ++g) {
    const io::GraspInput& grasp = contacts.grasps[g];
    const evaluator::EvalResult& result = evaluated[g];
    const Eigen::VectorXd radius = io::SurfaceRadius(result, directions);
    Json json = io::ResultToJson(result, grasp, directions, radius);
    const std::string label = contacts.many ? "grasp " + std::to_string(g) + ": " : "";

    // the surface as PLY
    if (!o.surface_out.empty()) {
      const std::string path = IndexedPath(o.surface_out, g, count);
      outputs.Stage(path, SurfacePlyText(result, directions, radius, path, label, warnings));
      json["surface_file"] = path;
    }

    // the object and the contacts as PLY
    if (!o.scene_out.empty()) {
      const std::string path = IndexedPath(o.scene_out, g, count);
      std::ostringstream ply;
      io::WriteScenePly(ply, model.mesh, grasp.contacts, io::DefaultArrowLength(model.mesh));
      outputs.Stage(path, ply.str());
      json["scene_file"] = path;
    }
    results.push_back(std::move(json));
  }

  // the document: shared blocks, then one result or the list
  Json doc;
  doc["grasp_version"] = GRASP_VERSION;
  doc["mesh"] = io::MeshToJson(object);
  // point contacts only, pad patches only (docs/contact-model.md), or both
  bool points = false, patches = false;
  for (const io::GraspInput& grasp : contacts.grasps) {
    for (const evaluator::Contact& c : grasp.contacts) (c.patch >= 0 ? patches : points) = true;
  }
  const std::string contact_model = patches ? (points ? "mixed" : "patch") : "point";
  doc["params"] = ParamsToJson(o, params, run.threads, directions.size(), contact_model);
  if (contacts.many) {
    doc["num_grasps"] = static_cast<int>(count);
    doc["results"] = std::move(results);
  } else {
    for (auto& [key, value] : results[0].items()) doc[key] = value;
  }
  const std::string text = io::DumpJson(doc);
  if (!o.json_out.empty()) outputs.Stage(o.json_out, text);
  std::vector<std::string> written = outputs.Targets();
  outputs.Commit();
  if (o.json_out.empty()) {
    std::cout << text << std::flush;
    return;
  }
  // the JSON went to a file: a short summary for a person, unless --quiet
  if (o.quiet) return;
  for (std::size_t g = 0; g < count; ++g) {
    std::cout << (contacts.many ? "grasp " + std::to_string(g) + ": " : "")
              << SummaryLine(evaluated[g], io::FormatText(params.directions)) << "\n";
  }
  std::cout << "wrote";
  for (std::size_t i = 0; i < written.size(); ++i) std::cout << (i ? ", " : " ") << written[i];
  std::cout << std::endl;
}

}  // namespace

CLI::App* AddEvalCommand(CLI::App& app, EvalOptions* o) {
  CLI::App* eval = app.add_subcommand(
      "eval",
      "Evaluate grasps of an object: force closure, epsilon, GWS volume and the disturbance-force "
      "surface S (per direction, the largest pushing force the grasp resists).");
  eval->add_option("--mesh", o->mesh,
                   "Object mesh (OBJ, STL, PLY, OFF or any format assimp reads). Its frame is "
                   "the object frame O; lengths are in its units.")
      ->type_name("FILE")
      ->required();
  CLI::Option* contacts =
      eval->add_option("--contacts", o->contacts,
                       "Contacts JSON: {\"contacts\": [{\"position\": [x,y,z], \"normal\": "
                       "[x,y,z]}, ...]} or {\"grasps\": [{\"contacts\": [...]}, ...]}; positions "
                       "in O, normals pointing into the object; an optional \"tangent\": [x,y,z] "
                       "sets the first friction-pyramid edge.")
          ->type_name("FILE");
  CLI::Option* poses =
      eval->add_option("--poses", o->poses,
                       "Instead of contacts, gripper poses X_OG (another planner's or a "
                       "dataset's): JSON {\"poses\": [4x4, ...]} or a plan document, an "
                       "ACRONYM-layout HDF5 (grasps/transforms), or a .npy (N, 4, 4). Each is "
                       "closed onto the object as `grasp plan` closes its own, checked for "
                       "collision and scored; the output is a plan document in the file's order "
                       "(docs/formats/poses.md). The mesh is in meters, as for plan.")
          ->type_name("FILE")
          ->excludes(contacts);
  eval->add_option("--pose-frame", o->pose_frame,
                   "With --poses: the frame the transforms place, grasp (our G) or acronym "
                   "(ACRONYM's hand frame H). Default: acronym for HDF5, grasp for the others.")
      ->type_name("grasp|acronym")
      ->needs(poses);
  eval->add_option("--gripper", o->gripper,
                   "With --poses: a built-in gripper (generic, panda, hand3, hand4, hand5) or a "
                   "gripper YAML file. Default: the config's, else panda.")
      ->type_name("NAME|FILE.yaml")
      ->needs(poses);
  eval->add_option("--config", o->config,
                   "With --poses: a planning config (YAML, the keys of `grasp plan`'s options) "
                   "for the closing, collision and score parameters; options given here win.")
      ->type_name("FILE.yaml")
      ->needs(poses);
  o->eval.Add(eval, evaluator::EvalParams{});
  o->run.Add(eval, EvalRunParams{});
  eval->add_option("--json", o->json_out,
                   "Write the results (JSON; with --poses a plan document) to FILE instead of "
                   "standard output, which then gets a one-line summary per grasp (with --poses, "
                   "of the poses) and the files written.")
      ->type_name("FILE");
  eval->add_option("--surface-out", o->surface_out,
                   "Write S as an ascii PLY triangle mesh in force space: vertex radius(u)*u, "
                   "vertex property radius. Directions without an eligible vertex are left out. "
                   "With several grasps: FILE_0.ply, FILE_1.ply, ... (--contacts only)")
      ->type_name("FILE.ply");
  eval->add_option("--scene-out", o->scene_out,
                   "Write the object mesh (grey) and the contacts (red arrows along the inward "
                   "normal, tip at the contact) as an ascii PLY in O. With several grasps: "
                   "FILE_0.ply, FILE_1.ply, ... (--contacts only)")
      ->type_name("FILE.ply");
  eval->add_flag("--strict", o->strict,
                 "Refuse contacts off the mesh surface or with normals pointing out of the object "
                 "(see --contact-tolerance) instead of warning about them (--contacts only).");
  eval->add_flag("--quiet", o->quiet,
                 "Print no warnings (open or non-manifold mesh, open S) and, with --json FILE, no "
                 "summary on standard output.");
  eval->footer(
      "Output files are written to temporaries in the same directory and renamed into place only "
      "when everything succeeded.\n"
      "Exit codes: 0 success (also when a grasp is not force closure), 2 bad input or option, 1 "
      "internal error.\n"
      "Example: grasp eval --mesh data/box_2x2x5.obj --contacts data/box_4contacts.json "
      "--gravity 0,0,-0.1 --surface-out box_surface.ply --json box_result.json\n"
      "Example with poses: grasp eval --mesh data/can.obj --gripper panda --poses "
      "can_grasps.json --json can_poses.json");
  return eval;
}

int RunEval(const EvalOptions& options) {
  return RunCommand(
      kCommand, options.quiet, [&](std::vector<std::string>* warnings) { Run(options, warnings); },
      "fewer --edges, contacts or directions?");
}

}  // namespace grasp::apps
