#include "apps/plan_options.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "apps/command_runner.h"
#include "apps/gripper_config.h"

namespace grasp::apps {
namespace {

/// The config key of an option: its long name without dashes, '-' as '_'.
std::string KeyOf(const CLI::Option* option) {
  std::string key = option->get_lnames().front();
  for (char& c : key) {
    if (c == '-') c = '_';
  }
  return key;
}

/// A YAML scalar, or a sequence of scalars joined by commas, as option text.
std::string NodeText(const YAML::Node& node, const std::string& where) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) {
    std::string text;
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsScalar()) throw InputError(where + ": expected a number or a list of numbers");
      text += (i ? "," : "") + node[i].Scalar();
    }
    return text;
  }
  throw InputError(where + ": expected a value or a list of values");
}

/// Reads the keys of a `params` block, keeping the value already there when a key is absent.
class ParamsReader {
 public:
  ParamsReader(const Json& params, const std::string& where) : params_(params), where_(where) {
    if (!params.is_object()) throw InputError(where + ": expected an object");
  }

  void Read(const char* key, std::string* value) const {
    if (const Json* j = Find(key)) {
      if (!j->is_string()) Fail(key, "a string");
      *value = j->get<std::string>();
    }
  }
  void Read(const char* key, int* value) const {
    if (const Json* j = Find(key)) {
      if (!j->is_number_integer()) Fail(key, "an integer");
      *value = j->get<int>();
    }
  }
  void Read(const char* key, std::uint64_t* value) const {
    if (const Json* j = Find(key)) {
      if (!j->is_number_unsigned()) Fail(key, "an integer >= 0");
      *value = j->get<std::uint64_t>();
    }
  }
  /// A number, or "inf" when `infinite` allows it.
  void Read(const char* key, double* value, bool infinite = false) const {
    if (const Json* j = Find(key)) {
      if (infinite && j->is_string() && j->get<std::string>() == "inf") {
        *value = std::numeric_limits<double>::infinity();
      } else if (j->is_number()) {
        *value = j->get<double>();
      } else {
        Fail(key, infinite ? "a number or \"inf\"" : "a number");
      }
    }
  }
  /// A number or "inf" as option text.
  void ReadText(const char* key, std::string* text) const {
    if (const Json* j = Find(key)) {
      if (j->is_string() && j->get<std::string>() == "inf") {
        *text = "inf";
      } else if (j->is_number()) {
        *text = FormatNumber(j->get<double>());
      } else {
        Fail(key, "a number or \"inf\"");
      }
    }
  }
  /// A list of `count` numbers as "a,b,c" ("" for null when `nullable`).
  void ReadList(const char* key, std::size_t count, std::string* text,
                bool nullable = false) const {
    const Json* j = Find(key);
    if (j == nullptr) return;
    if (nullable && j->is_null()) {
      *text = "";
      return;
    }
    if (!j->is_array() || j->size() != count) {
      Fail(key, "a list of " + std::to_string(count) + " numbers" + (nullable ? " or null" : ""));
    }
    std::string joined;
    for (std::size_t i = 0; i < count; ++i) {
      if (!(*j)[i].is_number()) Fail(key, "a list of " + std::to_string(count) + " numbers");
      joined += (i ? "," : "") + FormatNumber((*j)[i].get<double>());
    }
    *text = joined;
  }

 private:
  const Json* Find(const char* key) const {
    const auto it = params_.find(key);
    return it == params_.end() ? nullptr : &*it;
  }
  [[noreturn]] void Fail(const char* key, const std::string& expected) const {
    throw InputError(where_ + "." + key + ": expected " + expected + ", got " +
                     OneLine(params_.at(key).dump()));
  }

  const Json& params_;
  std::string where_;
};

}  // namespace

std::map<std::string, CLI::Option*> AddPlanOptions(CLI::App* c, PlanOptions* o) {
  std::vector<CLI::Option*> options;
  options.push_back(
      c->add_option("--gripper", o->gripper,
                    "Gripper: a built-in name (generic, panda, hand3, hand4, hand5) or a gripper "
                    "YAML file (configs/grippers/ has examples; README.md, \"Grippers\"). Default "
                    "panda.")
          ->type_name("NAME|FILE.yaml"));
  options.push_back(
      c->add_option("--sampler", o->sampler,
                    "Candidate sampler: antipodal (parallel jaw), multi_finger (hand), "
                    "contact_set (no gripper: --set-contacts surface points with opposing "
                    "normals, no collision check) or auto (antipodal for a parallel jaw, "
                    "multi_finger for a hand). Default auto.")
          ->type_name("NAME"));
  options.push_back(c->add_option("--samples", o->samples,
                                  "Sampler draws, >= 1; an antipodal draw proposes up to "
                                  "--approach-angles candidates. Default 500.")
                        ->type_name("N"));
  options.push_back(
      c->add_option("--top", o->top, "Grasps kept after merging near-duplicates, >= 1. Default 20.")
          ->type_name("K"));
  options.push_back(
      c->add_option("--score", o->score,
                    "Ranking score: min_radius (exact minimum disturbance-force radius), volume "
                    "(enclosed by S; slow with restricted disturbances on large meshes) or "
                    "epsilon (Ferrari-Canny). Default min_radius.")
          ->type_name("min_radius|volume|epsilon"));
  options.push_back(c->add_option("--seed", o->seed,
                                  "Random seed; the same seed gives the same grasps for any "
                                  "--threads. Default 0.")
                        ->type_name("S"));
  options.push_back(
      c->add_option("--threads", o->threads, "OpenMP threads, >= 0; 0 uses every core. Default 0.")
          ->type_name("N"));
  for (CLI::Option* option : AddEvaluatorOptions(c, &o->evaluator)) options.push_back(option);
  options.push_back(c->add_option("--table", o->table,
                                  "Support plane NX*x + NY*y + NZ*z = D in the object frame; "
                                  "the side the normal points away from is solid, and grippers "
                                  "reaching into it are rejected. Default none.")
                        ->type_name("NX,NY,NZ,D"));
  options.push_back(c->add_option("--approach-angles", o->approach_angles,
                                  "Antipodal: approach directions tried about each grasp axis, "
                                  "1 to 360. Default 4.")
                        ->type_name("N"));
  options.push_back(c->add_option("--opening-margin", o->opening_margin,
                                  "Antipodal: the jaw approaches opened to the antipodal pair's "
                                  "distance plus twice this (m), at most its maximum opening; "
                                  "inf opens it fully. Default 0.01.")
                        ->type_name("M|inf"));
  options.push_back(c->add_option("--pad-rays", o->pad_rays,
                                  "Antipodal: rays per side of each pad's ray grid, 1 to 64. "
                                  "Default 5.")
                        ->type_name("N"));
  options.push_back(
      c->add_option("--pad-contacts", o->pad_contacts,
                    "Antipodal: point contacts per pad at most, 2 to 16 (the "
                    "corners of the pad's contact patch, dropping those that lose the least "
                    "area; the hull grows steeply with them). Default 3.")
          ->type_name("N"));
  options.push_back(c->add_option("--pad-tolerance", o->pad_tolerance,
                                  "Antipodal: pad hits within this distance (m) of the first "
                                  "touch make the contact patch. Default 0.001.")
                        ->type_name("M"));
  options.push_back(c->add_option("--clearance", o->clearance,
                                  "Gap (m) the pads or fingertips are backed off from their "
                                  "touch for the collision check. Default 0.002.")
                        ->type_name("M"));
  options.push_back(c->add_option("--standoff", o->standoff,
                                  "Pre-grasp distance (m) along -z_G the straight approach "
                                  "starts from. Default 0.05.")
                        ->type_name("M"));
  options.push_back(c->add_option("--approach-step", o->approach_step,
                                  "Step (m) of the approach check for mesh grippers and hands "
                                  "(box grippers sweep exactly). Default 0.004.")
                        ->type_name("M"));
  options.push_back(c->add_option("--duplicate-distance", o->duplicate_distance,
                                  "Grasps whose poses are closer than this (m, translation plus "
                                  "--rotation-weight times the angle) are merged. Default 0.01.")
                        ->type_name("M"));
  options.push_back(c->add_option("--rotation-weight", o->rotation_weight,
                                  "Meters per radian of rotation in the pose distance. Default "
                                  "0.05.")
                        ->type_name("M"));
  options.push_back(c->add_option("--set-contacts", o->set_contacts,
                                  "contact_set sampler: contacts per set, 2 to 8. Default 3.")
                        ->type_name("K"));
  c->add_option("--config", o->config,
                "Planning config (YAML): the options above by long name with '_' for '-', e.g. "
                "'samples: 2000' or 'gravity: [0, 0, -0.1]'. Options on the command line win.")
      ->type_name("FILE.yaml");
  std::map<std::string, CLI::Option*> by_key;
  for (CLI::Option* option : options) by_key[KeyOf(option)] = option;
  return by_key;
}

void ApplyPlanConfig(const std::map<std::string, CLI::Option*>& by_key, const std::string& path) {
  if (path.empty()) return;
  const std::string where = "config '" + path + "'";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(where + ": " +
                     (std::filesystem::exists(path, error) ? "not a regular file" : "not found"));
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw InputError(where + ": expected a mapping of option: value");
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>("");
    const auto found = by_key.find(key);
    if (found == by_key.end()) {
      std::string allowed;
      for (const auto& [name, option] : by_key) allowed += (allowed.empty() ? "" : ", ") + name;
      throw InputError(where + ": unknown key '" + key + "' (allowed: " + allowed + ")");
    }
    CLI::Option* option = found->second;
    if (option->count() > 0) continue;  // the command line wins
    const std::string text = NodeText(item.second, where + ": " + key);
    try {
      option->add_result(text);
      option->run_callback();
    } catch (const CLI::Error& e) {
      throw InputError(where + ": " + key + ": '" + text + "' is not a valid value (" +
                       OneLine(e.what()) + ")");
    }
  }
}

PlanSettings ResolvePlanOptions(const PlanOptions& o) {
  PlanSettings s;
  planner::PlanParams& p = s.params;
  s.evaluator = ParseEvaluatorOptions(o.evaluator);
  p.eval = s.evaluator.params;

  // the gripper and the sampler that fits it
  s.gripper = LoadGripper(o.gripper);
  const bool jaw = s.gripper.kind == planner::GripperKind::kParallelJaw;
  if (o.sampler == "auto") {
    p.sampler = jaw ? planner::SamplerKind::kAntipodal : planner::SamplerKind::kMultiFinger;
  } else if (o.sampler == "antipodal") {
    p.sampler = planner::SamplerKind::kAntipodal;
  } else if (o.sampler == "multi_finger") {
    p.sampler = planner::SamplerKind::kMultiFinger;
  } else if (o.sampler == "contact_set") {
    p.sampler = planner::SamplerKind::kContactSet;
  } else {
    throw InputError("--sampler '" + o.sampler +
                     "': expected auto, antipodal, multi_finger or contact_set");
  }
  if (p.sampler == planner::SamplerKind::kAntipodal && !jaw) {
    throw InputError("--sampler antipodal needs a parallel-jaw gripper; '" + s.gripper.name() +
                     "' is a multi-finger hand (use multi_finger or auto)");
  }
  if (p.sampler == planner::SamplerKind::kMultiFinger && jaw) {
    throw InputError("--sampler multi_finger needs a multi-finger hand; '" + s.gripper.name() +
                     "' is a parallel jaw (use antipodal or auto)");
  }
  if (o.score == "min_radius") {
    p.score = planner::ScoreKind::kMinRadius;
  } else if (o.score == "volume") {
    p.score = planner::ScoreKind::kVolume;
  } else if (o.score == "epsilon") {
    p.score = planner::ScoreKind::kEpsilon;
  } else {
    throw InputError("--score '" + o.score + "': expected min_radius, volume or epsilon");
  }

  // counts and lengths
  auto require = [](bool ok, const std::string& option, const std::string& value,
                    const std::string& what) {
    if (!ok) throw InputError(option + " " + value + ": must be " + what);
  };
  require(o.samples >= 1 && o.samples <= 100000000, "--samples", std::to_string(o.samples),
          "between 1 and 100000000");
  require(o.top >= 1, "--top", std::to_string(o.top), ">= 1");
  require(o.threads >= 0, "--threads", std::to_string(o.threads), ">= 0");
  require(o.approach_angles >= 1 && o.approach_angles <= 360, "--approach-angles",
          std::to_string(o.approach_angles), "between 1 and 360");
  require(o.pad_rays >= 1 && o.pad_rays <= 64, "--pad-rays", std::to_string(o.pad_rays),
          "between 1 and 64");
  require(o.pad_contacts >= 2 && o.pad_contacts <= 16, "--pad-contacts",
          std::to_string(o.pad_contacts), "between 2 and 16");
  require(o.set_contacts >= 2 && o.set_contacts <= 8, "--set-contacts",
          std::to_string(o.set_contacts), "between 2 and 8");
  const std::pair<const char*, double> lengths[] = {{"--pad-tolerance", o.pad_tolerance},
                                                    {"--clearance", o.clearance},
                                                    {"--standoff", o.standoff},
                                                    {"--duplicate-distance", o.duplicate_distance},
                                                    {"--rotation-weight", o.rotation_weight}};
  for (const auto& [option, value] : lengths) {
    require(std::isfinite(value) && value >= 0.0, option, FormatNumber(value),
            "a finite number >= 0");
  }
  require(!std::isnan(o.opening_margin) && o.opening_margin >= 0.0, "--opening-margin",
          FormatNumber(o.opening_margin), "a number >= 0 or inf");
  require(std::isfinite(o.approach_step) && o.approach_step > 0.0, "--approach-step",
          FormatNumber(o.approach_step), "a finite number > 0");
  p.samples = o.samples;
  p.top = o.top;
  p.seed = o.seed;
  p.threads = o.threads;
  p.antipodal.approach_angles = o.approach_angles;
  p.antipodal.pad_rays = o.pad_rays;
  p.antipodal.opening_margin = o.opening_margin;
  p.antipodal.pad_tolerance = o.pad_tolerance;
  p.antipodal.max_pad_contacts = o.pad_contacts;
  p.contact_set.contacts = o.set_contacts;
  p.collision.clearance = o.clearance;
  p.collision.standoff = o.standoff;
  p.collision.approach_step = o.approach_step;
  p.duplicate_distance = o.duplicate_distance;
  p.distance.rotation_weight = o.rotation_weight;
  p.distance.symmetry = jaw && p.sampler == planner::SamplerKind::kAntipodal ? 2 : 1;

  // the support plane
  if (!o.table.empty()) {
    const std::vector<double> v = ParseNumberList(o.table, 4, "--table");
    const Eigen::Vector3d n(v[0], v[1], v[2]);
    if (!(n.norm() > 0.0)) throw InputError("--table '" + o.table + "': the normal is zero");
    planner::Plane plane;
    plane.normal = n.normalized();
    plane.offset = v[3] / n.norm();
    p.collision.table = plane;
  }
  return s;
}

Json PlanParamsToJson(const PlanOptions& o, const PlanSettings& s) {
  const planner::PlanParams& p = s.params;
  Json params;
  params["gripper"] = o.gripper;
  params["sampler"] = planner::ToString(p.sampler);
  params["samples"] = p.samples;
  params["top"] = p.top;
  params["score"] = planner::ToString(p.score);
  params["seed"] = p.seed;
  params["threads"] = p.threads;
  EvaluatorParamsToJson(s.evaluator, &params);
  if (p.collision.table) {
    Json table = Json::array();
    for (int i = 0; i < 3; ++i) table.push_back(p.collision.table->normal(i));
    table.push_back(p.collision.table->offset);
    params["table"] = table;
  } else {
    params["table"] = nullptr;
  }
  params["approach_angles"] = p.antipodal.approach_angles;
  params["opening_margin"] =
      std::isinf(p.antipodal.opening_margin) ? Json("inf") : Json(p.antipodal.opening_margin);
  params["pad_rays"] = p.antipodal.pad_rays;
  params["pad_contacts"] = p.antipodal.max_pad_contacts;
  params["pad_tolerance"] = p.antipodal.pad_tolerance;
  params["clearance"] = p.collision.clearance;
  params["standoff"] = p.collision.standoff;
  params["approach_step"] = p.collision.approach_step;
  params["duplicate_distance"] = p.duplicate_distance;
  params["rotation_weight"] = p.distance.rotation_weight;
  params["pose_symmetry"] = p.distance.symmetry;
  params["set_contacts"] = p.contact_set.contacts;
  params["config"] = o.config.empty() ? Json(nullptr) : Json(o.config);
  return params;
}

PlanOptions PlanOptionsFromParams(const Json& params, const std::string& where) {
  const ParamsReader r(params, where);
  PlanOptions o;
  r.Read("gripper", &o.gripper);
  r.Read("sampler", &o.sampler);
  r.Read("samples", &o.samples);
  r.Read("top", &o.top);
  r.Read("score", &o.score);
  r.Read("seed", &o.seed);
  r.Read("threads", &o.threads);

  // the evaluator's options
  EvaluatorOptions& e = o.evaluator;
  r.Read("mu", &e.mu);
  r.Read("edges", &e.edges);
  r.ReadText("mu_disturbance", &e.mu_disturbance);
  r.ReadList("gravity", 3, &e.gravity);
  r.ReadList("offset_wrench", 6, &e.offset_wrench);
  r.Read("directions", &e.directions);
  r.Read("task_region", &e.task_region);
  r.Read("algorithm", &e.algorithm);
  r.Read("buckets", &e.buckets);

  // the planner's
  r.ReadList("table", 4, &o.table, /*nullable=*/true);
  r.Read("approach_angles", &o.approach_angles);
  r.Read("opening_margin", &o.opening_margin, /*infinite=*/true);
  r.Read("pad_rays", &o.pad_rays);
  r.Read("pad_contacts", &o.pad_contacts);
  r.Read("pad_tolerance", &o.pad_tolerance);
  r.Read("clearance", &o.clearance);
  r.Read("standoff", &o.standoff);
  r.Read("approach_step", &o.approach_step);
  r.Read("duplicate_distance", &o.duplicate_distance);
  r.Read("rotation_weight", &o.rotation_weight);
  r.Read("set_contacts", &o.set_contacts);
  if (params.contains("config") && !params["config"].is_null()) r.Read("config", &o.config);
  return o;
}

}  // namespace grasp::apps
