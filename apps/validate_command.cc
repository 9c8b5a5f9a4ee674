#include "apps/validate_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "apps/command_runner.h"
#include "apps/interrupt.h"
#include "common/format.h"
#include "database/grasp_database.h"
#include "evaluator/disturbance.h"
#include "geometry/mesh_io.h"
#include "io/database_records.h"
#include "io/document_reader.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/json.h"
#include "io/masses_file.h"
#include "io/mesh_list.h"
#include "io/object_loader.h"
#include "io/params_io.h"
#include "io/plan_checks.h"
#include "io/plan_config.h"
#include "io/plan_document.h"
#include "io/scene_file.h"
#include "io/staged_outputs.h"
#include "io/text_values.h"
#include "io/threads.h"
#include "planner/plan_params.h"
#include "validate/further_pushes.h"
#include "validate/validate.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

namespace fs = std::filesystem;
using io::InputError;
using io::Json;

constexpr const char* kCommand = "grasp validate";

/// A progress bar on stderr: "grasp validate: [#####.....] 50% 5/10 grasps (object)".
void PrintProgress(const std::string& object, int done, int total) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? kWidth * done / total : kWidth;
  std::string bar(filled, '#');
  bar.append(kWidth - filled, '.');
  std::cerr << "\r" << kCommand << ": [" << bar << "] " << (total ? 100 * done / total : 100)
            << "% " << done << "/" << total << " grasps (" << object << ")" << std::flush;
  if (done == total) std::cerr << std::endl;
}

Json Optional(const std::optional<double>& value) {
  return value ? io::Number(*value) : Json(nullptr);
}

/// The collision pieces: the files given, or the mesh files of one folder (sorted by name).
std::vector<std::string> PartFiles(const std::vector<std::string>& given) {
  std::vector<std::string> files;
  for (const std::string& path : given) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<std::string> inside;
      for (const fs::directory_entry& entry : fs::directory_iterator(path, ec)) {
        if (entry.is_regular_file(ec)) inside.push_back(entry.path().string());
      }
      std::sort(inside.begin(), inside.end());
      if (inside.empty()) throw InputError("--object-parts '" + path + "': the folder is empty");
      files.insert(files.end(), inside.begin(), inside.end());
    } else if (!fs::exists(path, ec)) {
      throw InputError("--object-parts '" + path + "': no such file");
    } else {
      files.push_back(path);
    }
  }
  return files;
}

/// Most further push directions a run takes: each is a simulated push per grasp.
constexpr long long kMaxPushDirections = 200;

/// One grasp's `validations[]` entry: the trials' measurements, the plan's prediction and each
/// further push (`vertices`: their mesh vertices).
Json ValidationJson(const validate::GraspValidation& v, const validate::SimGrasp& g,
                    const std::vector<int>& vertices) {
  Json j;
  j["rank"] = v.rank;
  j["status"] = validate::ToString(v.status);
  j["message"] = v.message;
  j["hold_success"] = v.hold_success;
  j["hold_distance"] = io::Number(v.hold_distance);
  j["hold_angle"] = io::Number(v.hold_angle);
  j["hand_lag"] = io::Number(v.hand_lag);
  j["breaking_force"] = Optional(v.breaking_force);
  j["slip_distance"] = io::Number(v.slip_distance);
  j["slip_angle"] = io::Number(v.slip_angle);
  j["predicted_force"] = io::Number(v.predicted_force);
  j["force_ratio"] = Optional(v.force_ratio);
  j["squeeze"] = io::Number(v.squeeze);
  j["max_penetration"] = io::Number(v.max_penetration);
  j["settle_contacts"] = v.settle_contacts;
  j["settle_penetration"] = io::Number(v.settle_penetration);
  j["settle_normal_force"] = io::Number(v.settle_normal_force);
  j["settle_distance"] = io::Number(v.settle_distance);
  j["settle_angle"] = io::Number(v.settle_angle);
  j["sim_seconds"] = io::Number(v.sim_seconds);
  j["wall_seconds"] = io::Number(v.wall_seconds);
  j["min_radius"] = io::Number(g.min_radius);
  j["epsilon"] = io::Number(g.epsilon);
  j["volume"] = io::Number(g.volume);
  j["push_direction"] = g.has_worst ? io::Vector(g.worst_direction) : Json(nullptr);
  j["push_point"] = g.has_worst ? io::Vector(g.p_OWorst) : Json(nullptr);
  Json pushes = Json::array();
  for (std::size_t k = 0; k < v.pushes.size(); ++k) {
    const validate::PushValidation& push = v.pushes[k];
    Json pj;
    pj["direction"] = io::Vector(push.direction);
    pj["point"] = io::Vector(push.p_O);
    pj["vertex"] = vertices[k];
    pj["predicted_force"] = io::Number(push.predicted_force);
    pj["breaking_force"] = Optional(push.breaking_force);
    pj["force_ratio"] = Optional(push.force_ratio);
    pj["slip_distance"] = io::Number(push.slip_distance);
    pj["slip_angle"] = io::Number(push.slip_angle);
    pushes.push_back(pj);
  }
  j["pushes"] = pushes;
  return j;
}

/// The object to simulate: the plan's mesh as loaded, and the --object-parts files as its
/// collision pieces, in the plan's units.
validate::SimObject SimObjectOf(const io::LoadedObject& object,
                                const std::vector<std::string>& part_files, io::LengthUnit units) {
  validate::SimObject sim_object;
  sim_object.mesh = object.model.mesh;
  for (const std::string& file : part_files) {
    geometry::LoadedMesh part;
    try {
      io::CheckInputFile(file, "object part");
      part = geometry::LoadMesh(file);
    } catch (const std::exception& e) {
      throw InputError("--object-parts '" + file + "': " + e.what());
    }
    part.mesh.vertices /= io::UnitsPerMeter(units);
    sim_object.parts.push_back(std::move(part.mesh));
  }
  return sim_object;
}

/// An object's `objects[]` entry: its setup, each validation (in the request's order, the
/// ones simulated), the rank correlations and the hold rate.
Json ObjectEntry(const std::string& name, const std::string& mesh_path,
                 const std::vector<std::string>& part_files, const std::string& gripper_name,
                 const validate::ValidateParams& params, const validate::ValidateRequest& request,
                 const validate::ValidateResult& result,
                 const std::vector<std::vector<int>>& push_vertices) {
  // the object's entry
  Json out;
  out["name"] = name;
  out["mesh"] = mesh_path;
  out["collision"] = result.collision;
  out["parts"] = part_files;
  out["mass"] = io::Number(result.mass);
  out["gripper"] = gripper_name;
  out["grip_force"] = io::Number(result.grip_force);
  out["params"] = io::ParamsToJson(params);
  Json validations = Json::array();
  for (std::size_t k = 0; k < result.validations.size(); ++k) {
    const int i = result.indices[k];
    validations.push_back(
        ValidationJson(result.validations[k], request.grasps[i], push_vertices[i]));
  }
  out["validations"] = validations;
  out["interrupted"] = result.cancelled;
  Json spearman;
  spearman["min_radius"] = Optional(result.spearman_min_radius);
  spearman["epsilon"] = Optional(result.spearman_epsilon);
  spearman["volume"] = Optional(result.spearman_volume);
  out["spearman"] = spearman;
  out["hold_success_rate"] = io::Number(result.hold_success_rate);
  return out;
}

/// The surroundings of a scene plan: the scene file read again, its obstacles and support in O,
/// and up = z of W in O. The file must still be the plan's (its `scene` block).
validate::SimScene SimSceneOf(const std::string& path, const io::DocumentNode& doc,
                              const std::string& where) {
  io::SceneFile scene;
  validate::SimScene out;
  try {
    scene = io::ReadSceneFile(path);
    out.obstacles = io::ObstaclesInO(scene);
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  if (const auto block = doc.Find("scene"); !block || block->json() != io::SceneToJson(scene)) {
    throw InputError(where + ": scene '" + path +
                     "' is not the one the plan was made in (its object pose, obstacles or "
                     "support differ from the plan's scene block): plan again");
  }
  out.support = io::SupportInO(scene);
  out.up_O = (scene.X_WO.linear().transpose() * Eigen::Vector3d::UnitZ()).normalized();
  return out;
}

/// Validates the grasps of one plan document; returns its `objects[]` entry.
Json ValidatePlan(const Json& plan, const std::string& where, ValidateCommandOptions& o,
                  const std::vector<std::string>& part_files, const io::MassTable* masses,
                  const std::atomic<bool>* cancel, std::vector<std::string>* warnings) {
  if (!plan.is_object()) throw InputError(where + ": a plan document must be a JSON object");
  const io::DocumentNode doc(plan, where);
  const std::string name = doc.Get("object").Get("name").String();
  const std::string mesh_path = doc.Get("object").Get("mesh").Get("path").String();
  const io::DocumentNode grasps = doc.Get("grasps");
  if (!grasps.IsArray() || grasps.Size() == 0) {
    throw InputError(where + ": the plan has no grasps (nothing to validate)");
  }

  // the plan's settings: gripper, units, friction
  const io::PlanSetup setup = io::PlanSetupFromJson(doc.Get("params").json(), where + ": params");
  // a scene plan: its obstacles and support, static in the trials
  const validate::SimScene surroundings =
      setup.scene.empty() ? validate::SimScene() : SimSceneOf(setup.scene, doc, where);
  if (setup.params.sampler == planner::SamplerKind::kContactSet) {
    throw InputError(where +
                     ": planned with the contact_set sampler: its grasps are contact "
                     "sets without a gripper pose, nothing to simulate");
  }
  const gripper::Gripper gripper =
      io::ParseGripperYaml(doc.Get("gripper").Get("yaml").String(), where + ": gripper.yaml", "");
  validate::ValidateParams params;
  params.mu = setup.params.eval.friction.mu;
  o.params.Apply(&params);
  if (masses != nullptr) {
    const std::optional<double> kg = masses->Find(name, mesh_path);
    if (!kg) {
      throw InputError(where + ": --masses '" + masses->path + "' lists no mass for '" + name +
                       "' (nor for its mesh '" + io::ObjectNameOf(mesh_path) + "')");
    }
    params.mass = *kg;
  }
  // a plan ranked with the object's weight predicts the margin beyond it: the trials simulate
  // that mass unless told otherwise, and the disturbance trial pushes under gravity
  const double plan_mass = setup.params.mass;
  if (plan_mass > 0.0 && params.mass == 0.0) params.mass = plan_mass;
  if (plan_mass > 0.0 && std::abs(params.mass - plan_mass) > 1e-9 * plan_mass) {
    warnings->push_back(name + ": the plan ranked with a mass of " + FormatNumber(plan_mass) +
                        " kg and the trials simulate " + FormatNumber(params.mass) +
                        " kg: the predictions are the margins beyond the plan's weight");
  }
  evaluator::EvalParams push_eval = setup.params.eval;
  push_eval.gravity += planner::WeightOffset(plan_mass, gripper);

  // the object as the plan loaded it (vertex indices must match the plan's worst_vertex)
  io::ObjectLoadParams load;
  load.meters = true;
  load.units = setup.units;
  io::LoadedObject object;
  try {
    object = io::LoadObject(mesh_path, load);
  } catch (const std::exception& e) {
    throw InputError(where + ": cannot read mesh '" + mesh_path + "': " + e.what());
  }
  io::CheckPlanObject(doc.Get("object").Get("mesh").json(), object, where);
  const validate::SimObject sim_object = SimObjectOf(object, part_files, setup.units);

  // further pushes: the object as the evaluator sees it, with the plan's parameters
  std::optional<geometry::DirectionSet> push_directions;
  std::optional<evaluator::DisturbanceSet> push_set;
  if (!o.directions.empty()) {
    geometry::DirectionSpec spec;
    io::ParseText(o.directions, "--directions", FieldInfo("directions", ""), &spec);
    push_directions = geometry::BuildDirectionSet(spec);
    push_set = evaluator::BuildDisturbanceSet(object.model, setup.params.eval.disturbance);
  }
  std::vector<std::vector<int>> push_vertices;

  // the grasps
  validate::ValidateRequest request;
  request.object = &sim_object;
  request.scene = surroundings;
  request.gripper = gripper;
  request.params = params;
  request.params.threads = io::ThreadsToUse(request.params.threads);
  request.cancel = cancel;
  const int count = static_cast<int>(grasps.Size());
  const int n = o.top > 0 ? std::min(o.top, count) : count;
  for (int i = 0; i < n; ++i) {
    const planner::PlannedGrasp g = io::PlannedGraspFromJson(grasps.At(i), i, &gripper);
    io::CheckPlannedGrasp(g, gripper, where + ": grasps[" + std::to_string(i) + "]");
    validate::SimGrasp s = validate::SimGraspFromPlanned(g, sim_object.mesh);
    s.push_under_gravity = plan_mass > 0.0;
    push_vertices.emplace_back();
    if (push_directions) {
      s.pushes = validate::FurtherPushes(object.model, *push_set, push_eval, *push_directions,
                                         g.candidate.contacts, &push_vertices.back());
    }
    request.grasps.push_back(s);
  }
  if (!o.quiet && isatty(STDERR_FILENO)) {
    request.progress = [name](int done, int total) { PrintProgress(name, done, total); };
  }
  validate::ValidateResult result;
  try {
    result = validate::Validate(request);
  } catch (const std::runtime_error& e) {
    // MuJoCo's errors come from the scene, that is from the input
    if (std::string(e.what()).rfind("MuJoCo:", 0) == 0) throw InputError(where + ": " + e.what());
    throw;
  }
  for (const std::string& w : result.warnings) warnings->push_back(name + ": " + w);

  Json entry = ObjectEntry(name, mesh_path, part_files, gripper.name(), params, request, result,
                           push_vertices);
  entry["scene"] = setup.scene.empty() ? Json(nullptr) : Json(setup.scene);
  return entry;
}

/// A plan read from a database: the result it belongs to.
struct StoredSource {
  std::int64_t run_id = 0;
  std::string name;
  std::string content_hash;
};

/// The database rows of an `objects[]` entry: each validation, and the setup they share.
std::vector<std::pair<int, database::ValidationRecord>> ValidationRecords(const Json& entry) {
  Json setup = entry;
  setup.erase("validations");
  setup.erase("spearman");
  setup.erase("hold_success_rate");
  setup.erase("interrupted");
  const std::string setup_json = setup.dump();
  std::vector<std::pair<int, database::ValidationRecord>> out;
  for (const Json& v : entry["validations"]) {
    database::ValidationRecord r;
    r.status = v["status"].get<std::string>();
    r.hold_success = v["hold_success"].get<bool>();
    if (v["breaking_force"].is_number()) r.breaking_force = v["breaking_force"].get<double>();
    r.predicted_force = v["predicted_force"].get<double>();
    if (v["force_ratio"].is_number()) r.force_ratio = v["force_ratio"].get<double>();
    r.max_penetration = v["max_penetration"].get<double>();
    r.validation_json = v.dump();
    r.setup_json = setup_json;
    out.push_back({v["rank"].get<int>(), std::move(r)});
  }
  return out;
}

/// Checks the options and the output path before any work.
/// @throws InputError naming the option.
void CheckOptions(const ValidateCommandOptions& o) {
  if (o.plan.empty() == o.db.empty()) throw InputError("give either --plan or --db");
  if (!o.plan.empty() && (o.run != 0 || !o.object.empty())) {
    throw InputError("--run and --object select from a --db");
  }
  validate::ValidateParams check;
  o.params.Apply(&check);
  try {
    validate::ValidateValidateParams(check);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (!o.out.empty()) {
    io::CheckOutputPath(o.out, "--out");
    std::vector<std::pair<std::string, std::string>> inputs;
    if (!o.plan.empty()) inputs.push_back({o.plan, "--plan"});
    if (!o.db.empty()) inputs.push_back({o.db, "--db"});
    io::CheckNotAnInput(o.out, "--out", inputs);
    if (fs::path(o.out).extension() != ".json") {
      throw InputError("--out '" + o.out + "': the name must end in .json");
    }
  }
  if (!o.directions.empty()) {
    geometry::DirectionSpec spec;
    io::ParseText(o.directions, "--directions", FieldInfo("directions", ""), &spec);
    const long long count = geometry::DirectionCount(spec);
    if (count > kMaxPushDirections) {
      throw InputError("--directions " + o.directions + ": " + std::to_string(count) +
                       " directions, each a simulated push of every grasp; at most " +
                       std::to_string(kMaxPushDirections) + " (e.g. grid:45 or geodesic:1)");
    }
  }
  if (!o.masses.empty() && check.mass > 0.0) {
    throw InputError("give --mass or --masses, not both");
  }
}

/// The plans with where they come from: one file (a relative mesh path not found from here
/// looked up beside it), or the completed objects of one database run (`sources`: where each is
/// stored).
/// @throws InputError for a database with several runs or no completed object.
std::vector<std::pair<Json, std::string>> ReadPlans(const ValidateCommandOptions& o,
                                                    std::vector<StoredSource>* sources) {
  std::vector<std::pair<Json, std::string>> plans;
  if (!o.plan.empty()) {
    Json plan = io::ReadPlanDocument(o.plan);
    // a relative mesh path not found from here may be relative to the plan's directory
    if (plan.contains("object") && plan["object"].contains("mesh") &&
        plan["object"]["mesh"].contains("path") && plan["object"]["mesh"]["path"].is_string()) {
      const fs::path mesh = plan["object"]["mesh"]["path"].get<std::string>();
      const fs::path beside = fs::path(o.plan).parent_path() / mesh;
      std::error_code ec;
      if (mesh.is_relative() && !fs::exists(mesh, ec) && fs::exists(beside, ec)) {
        plan["object"]["mesh"]["path"] = beside.string();
      }
    }
    plans.push_back({plan, "plan '" + o.plan + "'"});
  } else {
    database::ResultFilter filter;
    if (o.run != 0) filter.run = o.run;
    if (!o.object.empty()) filter.object = o.object;
    const std::vector<database::StoredResult> results =
        database::GraspDatabase(o.db, database::OpenMode::kReadOnly).ReadResults(filter);
    std::set<std::int64_t> runs;
    for (const database::StoredResult& r : results) runs.insert(r.run_id);
    if (runs.size() > 1) {
      throw InputError("'" + o.db + "' holds " + std::to_string(runs.size()) +
                       " runs: pick one with --run ID (see 'grasp db stats')");
    }
    for (const database::StoredResult& r : results) {
      if (r.result.status == database::ResultStatus::kDone) {
        plans.push_back({io::PlanDocumentOf(r), "object '" + r.object.name + "'"});
        sources->push_back({r.run_id, r.object.name, r.object.content_hash});
      }
    }
    if (plans.empty()) {
      throw InputError("'" + o.db + "': no completed object" +
                       (o.object.empty() ? std::string() : " named '" + o.object + "'") +
                       (o.run ? " in run " + std::to_string(o.run) : std::string()));
    }
  }
  return plans;
}

void Run(ValidateCommandOptions& o, int* exit_code, std::vector<std::string>* warnings) {
  const InterruptGuard interrupt;
  CheckOptions(o);
  const std::vector<std::string> part_files = PartFiles(o.object_parts);
  std::optional<io::MassTable> masses;
  if (!o.masses.empty()) masses = io::ReadMassesFile(o.masses);
  std::vector<StoredSource> sources;  // --db: where each plan is stored
  const std::vector<std::pair<Json, std::string>> plans = ReadPlans(o, &sources);
  // the output overwrites none of the inputs (the meshes, the parts)
  if (!o.out.empty()) {
    std::vector<std::pair<std::string, std::string>> inputs;
    for (const std::string& part : part_files) inputs.push_back({part, "--object-parts"});
    for (const auto& [plan, where] : plans) {
      if (plan.contains("object") && plan["object"].contains("mesh") &&
          plan["object"]["mesh"].contains("path") && plan["object"]["mesh"]["path"].is_string()) {
        inputs.push_back({plan["object"]["mesh"]["path"].get<std::string>(), where + "'s mesh"});
      }
    }
    io::CheckNotAnInput(o.out, "--out", inputs);
  }
  if (!part_files.empty() && plans.size() > 1) {
    throw InputError("--object-parts belongs to one object: select it with --object NAME");
  }

  // --db: the validations go back into it, each object's as soon as it is simulated
  std::unique_ptr<database::GraspDatabase> store;
  if (!o.db.empty() && !o.no_store) {
    store = std::make_unique<database::GraspDatabase>(o.db, database::OpenMode::kCreate);
    store->CheckWritable();
  }

  // simulate, then the document
  Json objects = Json::array();
  int grasps = 0, held = 0;
  int stored = 0;
  for (std::size_t i = 0; i < plans.size() && interrupt.signal() == 0; ++i) {
    const auto& [plan, where] = plans[i];
    objects.push_back(ValidatePlan(plan, where, o, part_files, masses ? &*masses : nullptr,
                                   interrupt.cancel(), warnings));
    // an object cut short would replace a whole earlier simulation with a part of one
    if (store && !objects.back()["interrupted"].get<bool>()) {
      ++stored;
      const StoredSource& source = sources[i];
      store->WriteValidations(source.run_id, source.name, source.content_hash,
                              ValidationRecords(objects.back()));
    }
    for (const Json& v : objects.back()["validations"]) {
      ++grasps;
      held += v["hold_success"].get<bool>() ? 1 : 0;
    }
  }
  Json doc;
  doc["grasp_version"] = GRASP_VERSION;
  doc["source"] = o.plan.empty() ? o.db : o.plan;
  doc["objects"] = objects;
  // one object: its fields at the top too, as the issue names them
  if (objects.size() == 1) {
    doc["validations"] = objects[0]["validations"];
    doc["spearman"] = objects[0]["spearman"];
  }
  doc["hold_success_rate"] = io::Number(grasps > 0 ? static_cast<double>(held) / grasps : 0.0);
  doc["interrupted"] = interrupt.signal() != 0;
  io::WriteTextOutput(o.out, io::DumpJson(doc));
  if (interrupt.signal() != 0) {
    std::cerr << kCommand << ": interrupted by " << interrupt.signal_name() << ": kept the "
              << grasps << " grasp" << (grasps == 1 ? "" : "s") << " simulated (of "
              << objects.size() << " object" << (objects.size() == 1 ? "" : "s") << ") in "
              << (o.out.empty() ? std::string("the output") : "'" + o.out + "'")
              << (store ? "; stored the " + std::to_string(stored) + " objects finished in " + o.db
                        : std::string())
              << std::endl;
    *exit_code = 128 + interrupt.signal();
    return;
  }
  if (!o.out.empty() && !o.quiet) {
    std::cout << grasps << " grasps of " << objects.size() << " object"
              << (objects.size() == 1 ? "" : "s") << " validated; " << held << " held\nwrote "
              << o.out << (store ? "; stored the validations in " + o.db : std::string())
              << std::endl;
  }
}

}  // namespace

CLI::App* AddValidateCommand(CLI::App& app, ValidateCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Simulate planned grasps in MuJoCo: close and settle, hold (lift and shake under "
      "gravity), and push at the evaluator's worst vertex along its worst direction until the "
      "object slips; compare that breaking force with the predicted one.");
  cmd->add_option("--plan", o->plan, "A plan document (grasp plan --out FILE.json).")
      ->type_name("FILE.json");
  cmd->add_option("--db", o->db, "A grasp database: its completed objects.")->type_name("FILE");
  cmd->add_option("--run", o->run, "--db: the run (default: the only one).")->type_name("ID");
  cmd->add_option("--object", o->object, "--db: only this object.")->type_name("NAME");
  cmd->add_option("--object-parts", o->object_parts,
                  "Convex pieces of the object (files, or a folder of them, in the mesh's "
                  "units), e.g. a CoACD decomposition; default: the object's convex hull.")
      ->type_name("FILE...");
  cmd->add_option("--directions", o->directions,
                  "Further pushes of every grasp: along each direction of this set (grid:DEG or "
                  "geodesic:LEVEL, at most 200 directions) at that direction's worst vertex, "
                  "from the settled grasp; reported in pushes[]. Default: only the worst push.")
      ->type_name("SPEC")
      ->check(CLI::Validator(
          [](const std::string& value) -> std::string {
            return value.empty() ? "is empty: name a direction set (grid:DEG or geodesic:LEVEL)"
                                 : "";
          },
          "", "not-empty"));
  cmd->add_option("--masses", o->masses,
                  "Per-object masses: a CSV of name,kg lines (the object's name or its mesh's "
                  "file stem; e.g. data/ycb_masses.csv); replaces --mass and --density, and an "
                  "object it does not list is an error.")
      ->type_name("FILE.csv");
  cmd->add_option("--top", o->top, "Validate the first N grasps of each object (0: all).")
      ->type_name("N")
      ->check(CLI::Validator(
          [](const std::string& value) -> std::string {
            return value.find('-') == std::string::npos ? "" : "must be 0 or more, got " + value;
          },
          "", "non-negative"));
  cmd->add_flag("--no-store", o->no_store,
                "--db: do not store the validations in the database (by default each grasp's "
                "simulation is stored with it, replacing an earlier one; 'grasp db export' and "
                "'grasp report --db' show them).");
  cmd->add_option("--out", o->out,
                  "Write the results to FILE.json instead of standard output; standard output "
                  "then gets a summary.")
      ->type_name("FILE.json");
  o->params.Add(cmd, validate::ValidateParams{});
  cmd->add_flag("--quiet", o->quiet, "No progress bar, warnings or summary.");
  cmd->footer(
      "The output is written to a temporary file and renamed into place only when the run "
      "succeeded.\n"
      "Ctrl-C or SIGTERM: the grasps in flight finish (a second or two), the ones simulated are "
      "written with \"interrupted\": true and the command exits with 128 + the signal number "
      "(--db: an object cut short is not stored).\n"
      "Exit codes: 0 success, 2 bad input or option (also a scene MuJoCo rejects), 1 internal "
      "error, 130/143 interrupted.\n"
      "Example: grasp validate --plan can_grasps.json --top 5 --out can_validation.json");
  return cmd;
}

int RunValidate(ValidateCommandOptions& options) {
  int exit_code = 0;
  const int code = RunCommand(
      kCommand, options.quiet,
      [&](std::vector<std::string>* warnings) { Run(options, &exit_code, warnings); },
      "fewer grasps (--top)?");
  return code != 0 ? code : exit_code;
}

}  // namespace grasp::apps
