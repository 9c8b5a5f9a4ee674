// The extension grasp._grasp: a thin layer over grasp::io, the functions the commands use.
// Results leave as the commands' JSON (converted to Python values) so that field names and
// numbers are those of `grasp eval` and `grasp plan`; python/grasp/__init__.py turns them into
// numpy arrays and result classes. Long calls release the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "batch/build_database.h"
#include "database/grasp_database.h"
#include "geometry/mesh_io.h"
#include "io/acronym_file.h"
#include "io/database_records.h"
#include "io/eval_batch.h"
#include "io/eval_json.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/object_loader.h"
#include "io/params_io.h"
#include "io/plan_checks.h"
#include "io/plan_config.h"
#include "io/plan_document.h"
#include "io/pose_file.h"
#include "io/scene_file.h"
#include "io/scores.h"
#include "io/threads.h"
#include "planner/planner_model.h"
#include "planner/pose_grasps.h"
#include "report/pages.h"
#include "report/report_params.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace py = pybind11;

namespace grasp::python {
namespace {

/// Options as text by key (the Python layer writes each value as the command line would).
using Options = std::map<std::string, std::string>;

/// A gripper and what it was loaded from.
struct LoadedGripper {
  std::string source;  ///< the name or file given
  gripper::Gripper gripper;
};

/// One grasp's contacts as arrays: positions, normals and (optionally) tangents, K x 3 each,
/// and (optionally) each contact's pad patch (K ints, -1 a point contact) and share (K floats).
using ContactArrays =
    std::tuple<py::array_t<double, py::array::c_style | py::array::forcecast>,
               py::array_t<double, py::array::c_style | py::array::forcecast>,
               std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>,
               std::optional<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>>,
               std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>>;

/// One line, as the commands print errors.
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

/// True when `text` ends with `tail`.
bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

/// Raises FileNotFoundError for the library's missing-file messages, ValueError otherwise.
void SetInputError(const std::string& what) {
  const std::string message = OneLine(what);
  const bool missing = EndsWith(message, "does not exist") ||
                       EndsWith(message, ": file not found") ||
                       message.find(": no such file") != std::string::npos;
  PyErr_SetString(missing ? PyExc_FileNotFoundError : PyExc_ValueError, message.c_str());
}

/// JSON as Python values: objects as dicts (in order), arrays as lists, null as None.
py::object ToPython(const io::Json& json) {
  switch (json.type()) {
    case io::Json::value_t::null:
      return py::none();
    case io::Json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case io::Json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case io::Json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case io::Json::value_t::number_float:
      return py::float_(json.get<double>());
    case io::Json::value_t::string:
      return py::str(json.get<std::string>());
    case io::Json::value_t::array: {
      py::list list;
      for (const io::Json& item : json) list.append(ToPython(item));
      return std::move(list);
    }
    case io::Json::value_t::object: {
      py::dict dict;
      for (auto it = json.begin(); it != json.end(); ++it) dict[py::str(it.key())] = ToPython(*it);
      return std::move(dict);
    }
    default:
      return py::none();
  }
}

/// Sets each option field of `params` from its text, as the command line does.
/// @throws io::InputError for an unknown key (listing the keys) or a value the field rejects.
template <typename Params>
void ApplyOptions(const Options& options, Params* params) {
  for (const auto& [key, text] : options) {
    if (io::ApplyParamText(params, key, text, key)) continue;
    std::string keys;
    for (const io::FieldDoc& field : io::ListFields(*params)) {
      keys += (keys.empty() ? "" : ", ") + field.key;
    }
    throw io::InputError("unknown option '" + key + "' (options are " + keys + ")");
  }
}

/// An N x 3 array as rows of `out`; `what` names it in errors.
template <typename Matrix, typename Array>
Matrix RowsOf3(const Array& array, const std::string& what) {
  if (array.ndim() != 2 || array.shape(1) != 3) {
    std::string shape;
    for (py::ssize_t i = 0; i < array.ndim(); ++i) {
      shape += (i ? ", " : "") + std::to_string(array.shape(i));
    }
    throw io::InputError(what + " must be an (N, 3) array, not of shape (" + shape + ")");
  }
  Matrix out(array.shape(0), 3);
  const auto view = array.template unchecked<2>();
  for (py::ssize_t i = 0; i < array.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) out(i, k) = static_cast<typename Matrix::Scalar>(view(i, k));
  }
  return out;
}

/// The contacts of one grasp; `what` names it in errors ("grasps[2]").
io::GraspInput GraspOf(const ContactArrays& arrays, const std::string& what) {
  const auto& [positions, normals, tangents, patches, shares] = arrays;
  const Points3 p = RowsOf3<Points3>(positions, what + "positions");
  const Points3 n = RowsOf3<Points3>(normals, what + "normals");
  if (n.rows() != p.rows()) {
    throw io::InputError(what + "normals: " + std::to_string(n.rows()) + " rows for " +
                         std::to_string(p.rows()) + " positions");
  }
  Points3 t = Points3::Zero(p.rows(), 3);
  if (tangents) {
    t = RowsOf3<Points3>(*tangents, what + "tangents");
    if (t.rows() != p.rows()) {
      throw io::InputError(what + "tangents: " + std::to_string(t.rows()) + " rows for " +
                           std::to_string(p.rows()) + " positions");
    }
  }
  if (p.rows() == 0) throw io::InputError(what + "positions: no contacts");
  if (patches.has_value() != shares.has_value()) {
    throw io::InputError(what + "patches and shares: give both or neither");
  }
  if (patches && (patches->ndim() != 1 || patches->shape(0) != p.rows() || shares->ndim() != 1 ||
                  shares->shape(0) != p.rows())) {
    throw io::InputError(what + "patches and shares: one value per contact (" +
                         std::to_string(p.rows()) + ")");
  }
  io::GraspInput grasp;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    evaluator::Contact contact;
    contact.p_OC = p.row(i).transpose();
    contact.n_C = n.row(i).transpose();
    contact.t_C = t.row(i).transpose();
    if (patches) {
      const std::int64_t id = patches->at(i);
      if (id < -1 || id > std::numeric_limits<int>::max()) {
        throw io::InputError(what + "patches[" + std::to_string(i) + "]: must be -1 or >= 0");
      }
      contact.patch = static_cast<int>(id);
      contact.share = shares->at(i);
    }
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

std::shared_ptr<io::LoadedObject> LoadMeshFile(const std::string& path, const Options& options) {
  io::PlanSetup setup;  // holds the units field
  ApplyOptions(options, &setup);
  io::ObjectLoadParams load;
  load.units = setup.units;
  py::gil_scoped_release release;
  return std::make_shared<io::LoadedObject>(io::LoadObject(path, load));
}

std::shared_ptr<io::LoadedObject> MeshFromArrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& faces,
    const std::string& name) {
  const Points3 v = RowsOf3<Points3>(vertices, "vertices");
  const Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor> f =
      RowsOf3<Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor>>(faces, "faces");
  // CleanMesh checks the indices against the vertices; here only that they fit an int
  Triangles triangles(f.rows(), 3);
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (f(i, k) < std::numeric_limits<int>::min() || f(i, k) > std::numeric_limits<int>::max()) {
        throw io::InputError(name + ": face " + std::to_string(i) + " has vertex index " +
                             std::to_string(f(i, k)) + ", out of range for " +
                             std::to_string(v.rows()) + " vertices");
      }
      triangles(i, k) = static_cast<int>(f(i, k));
    }
  }
  py::gil_scoped_release release;
  return std::make_shared<io::LoadedObject>(
      io::MakeObject(geometry::CleanMesh(v, triangles, name), name));
}

/// (results, warnings): one `grasp eval` result per grasp.
py::tuple EvaluateMany(const io::LoadedObject& object, const std::vector<ContactArrays>& grasps,
                       const Options& options, int threads, double contact_tolerance, bool strict) {
  io::EvalBatchRequest request;
  ApplyOptions(options, &request.params);
  if (threads < 0 || threads > io::kMaxThreads) {
    throw io::InputError("threads must be in 0..." + std::to_string(io::kMaxThreads) +
                         " (0: every core), got " + std::to_string(threads));
  }
  request.threads = threads;
  request.contact_tolerance = contact_tolerance;
  request.strict = strict;
  request.many = grasps.size() != 1;
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    request.grasps.push_back(
        GraspOf(grasps[g], request.many ? "grasps[" + std::to_string(g) + "]." : ""));
  }
  std::vector<io::Json> results;
  io::Json params;
  io::EvalBatchResult batch;
  {
    py::gil_scoped_release release;
    ValidateFields(request.params);
    const geometry::DirectionSet directions =
        geometry::BuildDirectionSet(request.params.directions);
    io::CheckBatchSize(request.grasps.size(), directions, "evaluate_many",
                       "split the batch, or use coarser directions");
    batch = io::EvaluateBatch(object, directions, request);
    for (std::size_t g = 0; g < batch.results.size(); ++g) {
      const evaluator::EvalResult& result = batch.results[g];
      results.push_back(io::ResultToJson(result, request.grasps[g], directions,
                                         io::SurfaceRadius(result, directions)));
    }
    params = io::ParamsToJson(request.params);
    params["num_directions"] = directions.size();
  }
  py::list out;
  for (const io::Json& result : results) {
    py::dict dict = ToPython(result).cast<py::dict>();
    dict["params"] = ToPython(params);
    out.append(dict);
  }
  return py::make_tuple(out, batch.warnings);
}

LoadedGripper LoadGripper(const std::string& name_or_yaml) {
  py::gil_scoped_release release;
  LoadedGripper loaded;
  loaded.source = name_or_yaml;
  // YAML text has a line break; a name or a file name has none
  if (name_or_yaml.find('\n') != std::string::npos) {
    loaded.source = "<yaml>";
    loaded.gripper = io::ParseGripperYaml(name_or_yaml, "gripper YAML", "");
  } else {
    loaded.gripper = io::LoadGripper(name_or_yaml);
  }
  return loaded;
}

/// What a plan document of `object` says besides its grasps, as `grasp plan` writes it (no
/// output file). `settings` must outlive the result (it points at the gripper).
io::PlanDocumentInput DocumentInputOf(const io::LoadedObject& object, const io::PlanSetup& setup,
                                      const io::PlanSettings& settings) {
  io::PlanDocumentInput input;
  input.version = GRASP_VERSION;
  input.object_name = std::filesystem::path(object.path).stem().string();
  input.mesh = io::MeshToJson(object);
  input.gripper_source = setup.gripper;
  input.gripper = &settings.gripper;
  input.params = io::PlanParamsToJson(setup, settings);
  input.params["mesh"] = object.path;
  input.params["out"] = nullptr;
  return input;
}

/// (document, warnings): the `grasp plan` document of a run; in the scene file `scene_path`
/// ("" = none) when given, whose object `object` is.
py::tuple PlanGrasps(const io::LoadedObject& object, const LoadedGripper& gripper,
                     const Options& options, bool prune, const std::string& scene_path) {
  io::PlanSetup setup;
  setup.gripper = gripper.source;
  setup.units = object.units;
  ApplyOptions(options, &setup.params);
  std::optional<io::SceneFile> scene;
  if (!scene_path.empty()) {
    setup.scene = scene_path;
    scene = io::ReadSceneFile(scene_path);
    io::ApplySceneToSetup(*scene, &setup);
  }
  std::vector<std::string> warnings;
  io::Json document;
  // Ctrl-C: the planner's progress calls (from this thread) check for signals and cancel
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    const io::PlanSettings settings = io::ResolvePlanSetup(setup, gripper.gripper);
    if (settings.params.sampler != planner::SamplerKind::kContactSet) {
      io::CheckObjectUnits(object, settings.gripper);
    }
    // planning takes lengths as meters, as `grasp plan` loads its mesh
    const std::string meters = io::MetersWarning(object);
    if (!meters.empty()) warnings.push_back(meters);
    const planner::PlannerModel model(
        object.model, settings.gripper,
        scene ? io::ObstaclesInO(*scene) : std::vector<geometry::TriangleMesh>());
    if (scene) {
      for (std::string& warning : io::SceneWarnings(*scene, model)) {
        warnings.push_back(std::move(warning));
      }
    }
    planner::PlanRequest request;
    request.params = settings.params;
    request.params.threads = io::ThreadsToUse(request.params.threads);
    request.directions = &settings.directions;
    request.cancel = &cancel;
    request.prune = prune;
    request.progress = [&](long, long) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        cancel = true;
      }
    };
    const planner::PlanResult plan = planner::Plan(model, request);
    if (!interrupted) {
      if (plan.grasps.empty()) {
        warnings.push_back(
            "no force-closure, collision-free grasp was found (try more samples, another "
            "gripper or a larger mu)");
      }
      document = io::PlanDocument(DocumentInputOf(object, setup, settings), plan);
      if (scene) {
        io::AddSceneToPlan(*scene, model, settings.params.collision, plan, &document);
      }
    }
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt
  return py::make_tuple(ToPython(document), warnings);
}

/// (document, warnings): the pose document (`grasp eval --poses`) of poses X_OG, (N, 4, 4),
/// or of the poses file `path` when poses is empty.
py::tuple EvaluatePosesPy(
    const io::LoadedObject& object, const LoadedGripper& gripper,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& poses,
    const std::string& path, const std::string& frame, const Options& options) {
  io::PlanSetup setup;
  setup.gripper = gripper.source;
  setup.units = object.units;
  ApplyOptions(options, &setup.params);
  io::PoseFileRequest read;
  read.path = path;
  if (!frame.empty()) read.frame = io::PoseFrameFromString(frame, "frame");
  read.tcp_offset = io::AcronymTcpOffset(gripper.gripper);
  io::PoseSource source{path, "array", frame.empty() ? "grasp" : frame, read.tcp_offset};
  std::vector<Eigen::Isometry3d> X_OG;
  if (path.empty()) {
    if (poses.ndim() != 3 || poses.shape(1) != 4 || poses.shape(2) != 4 || poses.shape(0) == 0) {
      throw io::InputError("poses must have the shape (N, 4, 4) with N >= 1");
    }
    const io::PoseFrame pose_frame = read.frame.value_or(io::PoseFrame::kGrasp);
    const Eigen::Isometry3d X_HG = io::AcronymRootFrame(read.tcp_offset).inverse();
    for (py::ssize_t i = 0; i < poses.shape(0); ++i) {
      Eigen::Isometry3d X;
      for (int r = 0; r < 4; ++r) {
        for (int k = 0; k < 4; ++k) X.matrix()(r, k) = poses.at(i, r, k);
      }
      io::CheckRigidPose(X, "poses[" + std::to_string(i) + "]");
      X_OG.push_back(pose_frame == io::PoseFrame::kAcronym ? X * X_HG : X);
    }
    source.path = "";
  }
  std::vector<std::string> warnings;
  io::Json document;
  {
    py::gil_scoped_release release;
    if (!path.empty()) {
      io::PoseFile file = io::ReadPoseFile(read);
      X_OG = std::move(file.X_OG);
      source = io::PoseSource{path, file.format, io::ToString(file.frame), file.tcp_offset};
    }
    const io::PlanSettings settings = io::ResolvePlanSetup(setup, gripper.gripper);
    io::CheckObjectUnits(object, settings.gripper);
    const std::string meters = io::MetersWarning(object);
    if (!meters.empty()) warnings.push_back(meters);
    const planner::PlannerModel model(object.model, settings.gripper);
    planner::PoseRequest request;
    request.params = settings.params;
    request.params.threads = io::ThreadsToUse(request.params.threads);
    request.directions = &settings.directions;
    request.X_OG = std::move(X_OG);
    const planner::PoseResult result = planner::EvaluatePoses(model, request);
    document = io::PoseDocument(DocumentInputOf(object, setup, settings), source, result);
  }
  return py::make_tuple(ToPython(document), warnings);
}

/// `grasp report --plan`'s pages of plan documents (JSON texts).
void WriteReportPy(const std::vector<std::string>& documents, const std::string& out, int top) {
  std::vector<io::Json> plans;
  for (std::size_t i = 0; i < documents.size(); ++i) {
    plans.push_back(io::ParseJson(documents[i], "plan " + std::to_string(i)));
  }
  report::ReportParams params;
  params.top = top;
  py::gil_scoped_release release;
  report::WriteReport(plans, out, params);
}

/// `grasp report --db`'s pages.
void WriteDatabaseReportPy(const std::string& db, const std::string& out, std::int64_t run,
                           const std::string& object, int top) {
  report::ReportParams params;
  params.top = top;
  py::gil_scoped_release release;
  const report::DatabasePlans stored = report::ReadDatabasePlans(db, run, object);
  report::WriteReport(stored.plans, out, params, stored.failures);
}

/// A stored grasp: its columns and its `grasp plan` JSON.
io::Json StoredGraspJson(const database::GraspRecord& g) {
  io::Json out;
  out["rank"] = g.rank;
  out["score"] = io::Number(g.score);
  out["position"] = io::Vector(g.p_OG);
  out["quaternion_wxyz"] = io::Vector(g.q_OG_wxyz);
  out["approach"] = io::Vector(g.approach);
  out["width"] = io::Number(g.width);
  out["draw"] = g.draw;
  out["num_contacts"] = g.num_contacts;
  out["scores"] = io::ScoresToJson(g.scores);
  out["grasp"] = io::Json::parse(g.grasp_json);
  out["validation"] = g.validation ? io::ValidationJson(*g.validation) : io::Json(nullptr);
  return out;
}

/// The stored results passing the filter, as JSON: run, object, status, grasps.
io::Json StoredResults(const std::string& path, const database::ResultFilter& filter) {
  database::GraspDatabase db(path, database::OpenMode::kReadOnly);
  io::Json out = io::Json::array();
  for (const database::StoredResult& r : db.ReadResults(filter)) {
    io::Json j;
    j["run"] = r.run_id;
    io::Json& object = j["object"];
    object["name"] = r.object.name;
    object["path"] = r.object.path;
    object["content_hash"] = r.object.content_hash;
    object["num_vertices"] = r.object.num_vertices ? io::Json(*r.object.num_vertices) : nullptr;
    object["num_faces"] = r.object.num_faces ? io::Json(*r.object.num_faces) : nullptr;
    object["volume"] = r.object.volume ? io::Number(*r.object.volume) : nullptr;
    object["bbox_min"] = r.object.bbox_min ? io::Vector(*r.object.bbox_min) : nullptr;
    object["bbox_max"] = r.object.bbox_max ? io::Vector(*r.object.bbox_max) : nullptr;
    j["status"] = database::ToString(r.result.status);
    j["reason"] = r.result.reason;
    j["seconds"] = io::Number(r.result.seconds);
    j["finished"] = r.finished;
    io::Json grasps = io::Json::array();
    for (const database::GraspRecord& g : r.result.grasps) grasps.push_back(StoredGraspJson(g));
    j["grasps"] = grasps;
    out.push_back(j);
  }
  return out;
}

/// The runs with their gripper and counts, as JSON.
io::Json StoredRuns(const std::string& path) {
  database::GraspDatabase db(path, database::OpenMode::kReadOnly);
  io::Json out = io::Json::array();
  for (const database::StoredRun& r : db.ReadRuns()) {
    io::Json j;
    j["id"] = r.id;
    j["config_hash"] = r.run.config_hash;
    j["config"] = io::Json::parse(r.run.config_json);
    j["version"] = r.run.version;
    j["seed"] = r.run.seed;
    j["gripper"] = {{"name", r.gripper.name}, {"type", r.gripper.type}, {"yaml", r.gripper.yaml}};
    j["created"] = r.created;
    j["objects_done"] = r.objects_done;
    j["objects_failed"] = r.objects_failed;
    j["grasps"] = r.grasps;
    out.push_back(j);
  }
  return out;
}

}  // namespace
}  // namespace grasp::python

// grasp.build_database: batch::BuildDatabase, `grasp db build` as a call (its own block)
namespace grasp::python {
namespace {

/// Builds a database as `grasp db build` does, with the GIL released: the build runs on its
/// own thread while this one checks for Ctrl-C, which sets the build's cancel flag (the objects
/// in flight are dropped) and then raises KeyboardInterrupt. Returns the build's counts.
py::dict BuildDatabase(const std::string& meshes, const std::string& db, const std::string& config,
                       const Options& plan_options, const Options& build_options) {
  batch::BuildRequest request;
  request.meshes = meshes;
  request.db = db;
  if (!config.empty()) io::ReadPlanConfig(config, &request.setup);
  io::CheckNoScene(request.setup, "build_database");
  ApplyOptions(plan_options, &request.setup);
  ApplyOptions(build_options, &request.params);
  request.version = GRASP_VERSION;
  std::atomic<bool> cancel{false};
  request.cancel = &cancel;
  batch::BuildResult result;
  std::exception_ptr error;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::atomic<bool> finished{false};
    std::thread build([&] {
      try {
        result = batch::BuildDatabase(request);
      } catch (...) {
        error = std::current_exception();
      }
      finished = true;
    });
    while (!finished) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      py::gil_scoped_acquire acquire;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;
        cancel = true;
      }
    }
    build.join();
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt
  if (error) std::rethrow_exception(error);
  py::dict out;
  out["run"] = result.run_id;
  out["config_hash"] = result.config_hash;
  out["objects"] = result.objects;
  out["skipped"] = result.skipped;
  out["planned"] = result.to_plan;
  out["done"] = result.done;
  out["failed"] = result.failed;
  out["planned_elsewhere"] = result.claimed_elsewhere;
  out["not_planned"] = result.not_planned;
  out["grasps"] = result.grasps_written;
  out["seconds"] = result.seconds;
  return out;
}

}  // namespace

/// Adds build_database to the extension.
void AddBuildDatabase(py::module_& m) {
  m.def("build_database", &BuildDatabase, py::arg("meshes"), py::arg("db"), py::arg("config"),
        py::arg("plan_options"), py::arg("build_options"));
}

}  // namespace grasp::python

PYBIND11_MODULE(_grasp, m) {
  using namespace grasp;
  using namespace grasp::python;
  m.doc() = "The grasp library's extension; use the package grasp.";
  m.attr("__version__") = GRASP_VERSION;

  // the library's input errors as ValueError / FileNotFoundError with the CLI's message
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      SetInputError(e.what());
    } catch (const geometry::MeshError& e) {
      SetInputError(e.what());
    } catch (const database::DatabaseError& e) {
      SetInputError(e.what());
    } catch (const std::invalid_argument& e) {
      SetInputError(e.what());
    } catch (const io::Json::exception& e) {
      PyErr_SetString(PyExc_ValueError,
                      (std::string("stored JSON is malformed: ") + e.what()).c_str());
    }
  });

  py::class_<io::LoadedObject, std::shared_ptr<io::LoadedObject>>(m, "Mesh")
      .def_static("load", &LoadMeshFile, py::arg("path"), py::arg("options"))
      .def_static("from_arrays", &MeshFromArrays, py::arg("vertices"), py::arg("faces"),
                  py::arg("name"))
      .def_property_readonly("path", [](const io::LoadedObject& o) { return o.path; })
      .def_property_readonly("warnings", [](const io::LoadedObject& o) { return o.warnings; })
      .def_property_readonly("info",
                             [](const io::LoadedObject& o) { return ToPython(io::MeshToJson(o)); })
      .def_property_readonly(
          "vertices",
          [](const io::LoadedObject& o) {
            const Points3& v = o.model.mesh.vertices;
            py::array_t<double> out({static_cast<py::ssize_t>(v.rows()), py::ssize_t{3}});
            std::copy(v.data(), v.data() + v.size(), out.mutable_data());
            return out;
          })
      .def_property_readonly("faces", [](const io::LoadedObject& o) {
        const Triangles& t = o.model.mesh.triangles;
        py::array_t<std::int64_t> out({static_cast<py::ssize_t>(t.rows()), py::ssize_t{3}});
        std::copy(t.data(), t.data() + t.size(), out.mutable_data());
        return out;
      });

  m.def("evaluate_many", &EvaluateMany, py::arg("mesh"), py::arg("grasps"), py::arg("options"),
        py::arg("threads"), py::arg("contact_tolerance"), py::arg("strict"));

  py::class_<LoadedGripper>(m, "Gripper")
      .def_static("load", &python::LoadGripper, py::arg("name_or_yaml"))
      .def_property_readonly("name", [](const LoadedGripper& g) { return g.gripper.name(); })
      .def_property_readonly(
          "type", [](const LoadedGripper& g) { return gripper::ToString(g.gripper.kind); })
      .def_property_readonly("source", [](const LoadedGripper& g) { return g.source; })
      .def_property_readonly("grip_force",
                             [](const LoadedGripper& g) { return g.gripper.grip_force; })
      .def_property_readonly("max_span",
                             [](const LoadedGripper& g) { return gripper::MaxSpan(g.gripper); })
      .def_property_readonly("yaml",
                             [](const LoadedGripper& g) { return io::GripperToYaml(g.gripper); });

  m.def("plan", &PlanGrasps, py::arg("mesh"), py::arg("gripper"), py::arg("options"),
        py::arg("prune") = true, py::arg("scene") = "");

  // a scene file as read: the plan document's `scene` block, the object's mesh and units
  m.def(
      "read_scene",
      [](const std::string& path) {
        io::Json out;
        {
          py::gil_scoped_release release;
          const io::SceneFile scene = io::ReadSceneFile(path);
          out = io::SceneToJson(scene);
          out["object_mesh"] = scene.object_mesh;
          out["object_units"] =
              scene.object_units ? io::Json(io::ToString(*scene.object_units)) : io::Json(nullptr);
        }
        return ToPython(out);
      },
      py::arg("path"));

  m.def("evaluate_poses", &EvaluatePosesPy, py::arg("mesh"), py::arg("gripper"), py::arg("poses"),
        py::arg("path"), py::arg("frame"), py::arg("options"));

  m.def("write_report", &WriteReportPy, py::arg("documents"), py::arg("out"), py::arg("top"));
  m.def("write_database_report", &WriteDatabaseReportPy, py::arg("db"), py::arg("out"),
        py::arg("run"), py::arg("object"), py::arg("top"));

  m.def("builtin_grippers", &gripper::BuiltinGripperNames);

  m.def(
      "db_runs",
      [](const std::string& path) {
        io::Json runs;
        {
          py::gil_scoped_release release;
          runs = StoredRuns(path);
        }
        return ToPython(runs);
      },
      py::arg("path"));
  m.def(
      "db_results",
      [](const std::string& path, std::optional<std::string> object,
         std::optional<std::int64_t> run, int top, std::optional<double> min_score,
         bool include_failed) {
        database::ResultFilter filter;
        filter.object = object;
        filter.run = run;
        filter.top = top;
        filter.min_score = min_score;
        filter.include_failed = include_failed;
        io::Json results;
        {
          py::gil_scoped_release release;
          results = StoredResults(path, filter);
        }
        return ToPython(results);
      },
      py::arg("path"), py::arg("object"), py::arg("run"), py::arg("top"), py::arg("min_score"),
      py::arg("include_failed"));

  AddBuildDatabase(m);
}
