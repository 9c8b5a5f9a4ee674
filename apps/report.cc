#include "apps/report.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>

#include <Eigen/Geometry>

#include "apps/evaluator_options.h"
#include "apps/gripper_config.h"
#include "apps/html.h"
#include "apps/option_parsing.h"
#include "apps/plan_options.h"
#include "apps/report_assets.h"
#include "evaluator/evaluate.h"
#include "evaluator/object_model.h"
#include "geometry/mesh_io.h"
#include "planner/gripper_geometry.h"

namespace grasp::apps {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A number rounded to 7 significant digits (short in the page, exact enough to draw);
/// null when not finite.
Json Rounded(double value) {
  if (!std::isfinite(value)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof(text), "%.7g", value);
  return std::strtod(text, nullptr);
}

/// Points as one flat list x0, y0, z0, x1, ... .
Json FlatPoints(const Eigen::Ref<const Points3>& points) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (int k = 0; k < 3; ++k) out.push_back(Rounded(points(i, k)));
  }
  return out;
}

Json Point(const Eigen::Vector3d& p) {
  return Json::array({Rounded(p.x()), Rounded(p.y()), Rounded(p.z())});
}

/// Reads the fields of one plan document; messages start with `where`.
class DocReader {
 public:
  explicit DocReader(std::string where) : where_(std::move(where)) {}

  const Json& Get(const Json& parent, const std::string& path, const std::string& key) const {
    if (!parent.is_object() || !parent.contains(key)) Fail(path + key, "is missing");
    return parent[key];
  }
  std::string String(const Json& parent, const std::string& path, const std::string& key) const {
    const Json& j = Get(parent, path, key);
    if (!j.is_string()) Fail(path + key, "must be a string");
    return j.get<std::string>();
  }
  double NumberOr(const Json& parent, const std::string& key, double fallback) const {
    if (!parent.is_object() || !parent.contains(key) || !parent[key].is_number()) return fallback;
    return parent[key].get<double>();
  }
  Eigen::Vector3d Vector3(const Json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) Fail(path, "must be a list of 3 numbers");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      if (!j[k].is_number()) Fail(path, "must be a list of 3 finite numbers");
      v(k) = j[k].get<double>();
    }
    return v;
  }
  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw InputError(where_ + ": " + field + " " + problem);
  }
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

/// One grasp of the document: its pose, opening and contacts.
struct DocGrasp {
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  double opening = 0.0;  ///< jaw opening (or width when the document has none), m
  std::vector<evaluator::Contact> contacts;
  std::vector<Eigen::Vector3d> p_GTips;  ///< hands: the plan's fingertip centres (may be empty)
};

DocGrasp ReadGrasp(const Json& g, int index, const DocReader& r) {
  const std::string at = "grasps[" + std::to_string(index) + "].";
  DocGrasp grasp;
  const Json& matrix = r.Get(r.Get(g, at, "pose"), at + "pose.", "matrix");
  if (!matrix.is_array() || matrix.size() != 4) r.Fail(at + "pose.matrix", "must be 4 rows");
  Eigen::Matrix4d X;
  for (int i = 0; i < 4; ++i) {
    if (!matrix[i].is_array() || matrix[i].size() != 4) {
      r.Fail(at + "pose.matrix", "must be 4 rows of 4 numbers");
    }
    for (int j = 0; j < 4; ++j) {
      if (!matrix[i][j].is_number()) r.Fail(at + "pose.matrix", "must hold finite numbers");
      X(i, j) = matrix[i][j].get<double>();
    }
  }
  grasp.X_OG.matrix() = X;
  grasp.opening = r.NumberOr(g, "opening", r.NumberOr(g, "width", 0.0));
  if (g.contains("fingertips") && g["fingertips"].is_array()) {
    for (std::size_t t = 0; t < g["fingertips"].size(); ++t) {
      grasp.p_GTips.push_back(
          r.Vector3(g["fingertips"][t], at + "fingertips[" + std::to_string(t) + "]"));
    }
  }
  const Json& contacts = r.Get(g, at, "contacts");
  if (!contacts.is_array() || contacts.empty()) r.Fail(at + "contacts", "must be a non-empty list");
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const std::string cat = at + "contacts[" + std::to_string(c) + "].";
    evaluator::Contact contact;
    contact.p_OC = r.Vector3(r.Get(contacts[c], cat, "position"), cat + "position");
    contact.n_C = r.Vector3(r.Get(contacts[c], cat, "normal"), cat + "normal");
    if (contacts[c].contains("tangent")) {
      contact.t_C = r.Vector3(contacts[c]["tangent"], cat + "tangent");
    }
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

/// The gripper's collision shapes at a grasp, in G. Hands: the plan's fingertips when it has
/// one per finger; otherwise (older documents) each fingertip sits where a contact puts it (the
/// contact backed off by the tip radius along the outward normal, on the finger nearest it),
/// the other fingers fully closed.
std::vector<planner::CollisionShape> GripperShapesAt(const planner::GripperModel& model,
                                                     const DocGrasp& grasp) {
  const planner::Gripper& gripper = model.gripper;
  if (gripper.kind == planner::GripperKind::kParallelJaw) {
    return planner::JawShapes(model, grasp.opening);
  }
  const planner::MultiFingerParams& hand = gripper.hand;
  if (grasp.p_GTips.size() == hand.fingers.size()) return planner::HandShapes(hand, grasp.p_GTips);
  std::vector<Eigen::Vector3d> p_GTips;
  for (const planner::FingerParams& finger : hand.fingers) p_GTips.push_back(finger.p_GClosed);
  const Eigen::Isometry3d X_GO = grasp.X_OG.inverse();
  for (const evaluator::Contact& contact : grasp.contacts) {
    const Eigen::Vector3d p_GT = X_GO * (contact.p_OC - hand.tip_radius * contact.n_C.normalized());
    // the finger whose closing stroke passes nearest
    int best = 0;
    double best_distance = kInf;
    for (std::size_t i = 0; i < hand.fingers.size(); ++i) {
      const Eigen::Vector3d a = hand.fingers[i].p_GOpen, b = hand.fingers[i].p_GClosed;
      const double t = std::clamp((p_GT - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      const double distance = (a + t * (b - a) - p_GT).norm();
      if (distance < best_distance) {
        best_distance = distance;
        best = static_cast<int>(i);
      }
    }
    p_GTips[best] = p_GT;
  }
  return planner::HandShapes(hand, p_GTips);
}

/// The outline of a grasp's gripper, in O: boxes as their 8 corners (corner i has the +x half
/// when bit 0 is set, +y for bit 1, +z for bit 2), capsules as segments with a radius,
/// spheres as centre and radius. Mesh parts are drawn as their bounding boxes.
Json GripperOutline(const std::vector<planner::CollisionShape>& shapes,
                    const Eigen::Isometry3d& X_OG) {
  Json boxes = Json::array(), segments = Json::array(), spheres = Json::array();
  auto add_box = [&](const Eigen::Isometry3d& X_OS, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
    Json corners = Json::array();
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p_S((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                (i & 4) ? hi.z() : lo.z());
      for (const Json& v : Point(X_OS * p_S)) corners.push_back(v);
    }
    boxes.push_back(corners);
  };
  for (const planner::CollisionShape& shape : shapes) {
    const Eigen::Isometry3d X_OS = X_OG * shape.X_GS;
    switch (shape.kind) {
      case planner::ShapeKind::kBox:
        add_box(X_OS, -0.5 * shape.size, 0.5 * shape.size);
        break;
      case planner::ShapeKind::kSphere: {
        Json sphere = Point(X_OS.translation());
        sphere.push_back(Rounded(shape.size.x()));
        spheres.push_back(sphere);
        break;
      }
      case planner::ShapeKind::kCapsule: {
        const Eigen::Vector3d half(0.0, 0.0, 0.5 * shape.size.y());
        Json segment = Point(X_OS * (-half));
        for (const Json& v : Point(X_OS * half)) segment.push_back(v);
        segment.push_back(Rounded(shape.size.x()));
        segments.push_back(segment);
        break;
      }
      case planner::ShapeKind::kMesh:
        if (shape.mesh != nullptr && shape.mesh->mesh().num_vertices() > 0) {
          const Points3& v = shape.mesh->mesh().vertices;
          add_box(X_OS, v.colwise().minCoeff().transpose(), v.colwise().maxCoeff().transpose());
        }
        break;
    }
  }
  Json out;
  out["boxes"] = boxes;
  out["segments"] = segments;
  out["spheres"] = spheres;
  return out;
}

/// The metrics shown per grasp, in table order.
const char* const kMetricKeys[] = {"status",           "force_closure",   "min_radius",
                                   "min_radius_exact", "volume",          "epsilon",
                                   "gws_volume",       "num_hyperplanes", "closed"};

/// A number from a metrics block (+inf for null radii: the document writes inf as null).
double MetricValue(const Json& metrics, const char* key, double null_value) {
  if (!metrics.is_object() || !metrics.contains(key)) return null_value;
  const Json& j = metrics[key];
  return j.is_number() ? j.get<double>() : null_value;
}

/// JSON text safe inside a <script> element ('<' written as \u003c).
std::string ScriptJson(const Json& data) {
  const std::string text = data.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// A directory staged beside its target and renamed into place by Commit; removed unless
/// committed.
class StagedDirectory {
 public:
  explicit StagedDirectory(const std::string& target) : target_(target) {
    // the target: absent, an empty directory or an earlier report
    if (target.empty()) throw InputError("--out: the directory name is empty");
    std::error_code error;
    fs::path path(target);
    if (path.filename().empty()) path = path.parent_path();  // "dir/"
    target_ = path;
    const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, error)) {
      throw InputError("--out '" + target + "': directory '" + parent.string() +
                       "' does not exist");
    }
    if (fs::exists(path, error)) {
      if (!fs::is_directory(path, error)) {
        throw InputError("--out '" + target + "' exists and is not a directory");
      }
      if (!fs::is_empty(path, error) && !fs::exists(path / "index.html", error)) {
        throw InputError("--out '" + target +
                         "' is a directory that holds no report (choose an empty or new one)");
      }
    }
    staging_ = parent / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
    fs::remove_all(staging_, error);
    if (!fs::create_directory(staging_, error)) {
      throw InputError("--out '" + target + "': cannot create a directory in '" + parent.string() +
                       "': " + error.message());
    }
  }
  ~StagedDirectory() {
    std::error_code ignored;
    if (!staging_.empty()) fs::remove_all(staging_, ignored);
  }
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Writes a file into the staging directory.
  void Write(const std::string& name, const std::string& contents) {
    const fs::path path = staging_ / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << contents;
    out.close();
    if (!out) throw InputError("cannot write '" + (target_ / name).string() + "' (disk full?)");
  }

  /// Moves the staged directory onto the target (an earlier one is removed).
  void Commit() {
    std::error_code error;
    fs::path old;
    if (fs::exists(target_, error)) {
      old = staging_.string() + ".old";
      fs::remove_all(old, error);
      fs::rename(target_, old, error);
      if (error) {
        throw InputError("cannot replace '" + target_.string() + "': " + error.message());
      }
    }
    fs::rename(staging_, target_, error);
    if (error) {
      if (!old.empty()) fs::rename(old, target_, error);
      throw InputError("cannot create '" + target_.string() + "': " + error.message());
    }
    staging_.clear();
    if (!old.empty()) fs::remove_all(old, error);
  }

 private:
  fs::path target_;
  fs::path staging_;
};

}  // namespace

std::vector<std::string> ReportFileNames(const std::vector<std::string>& object_names) {
  constexpr std::size_t kMaxLength = 100;
  std::vector<std::string> names;
  std::set<std::string> used = {"index"};
  for (const std::string& object : object_names) {
    // safe characters only
    std::string base;
    for (char c : object) {
      const bool safe =
          std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
      base += safe ? c : '_';
    }
    if (base.size() > kMaxLength) base.resize(kMaxLength);
    if (base.empty() || base[0] == '.') base = "object" + base;
    // unique, ignoring case
    std::string name = base;
    for (int n = 2; used.count(Lower(name)); ++n) name = base + "_" + std::to_string(n);
    used.insert(Lower(name));
    names.push_back(name);
  }
  return names;
}

geometry::DirectionSet CircleDirections(int a, int b, int count) {
  geometry::DirectionSet set;
  set.directions.setZero(count, 3);
  set.weights = Eigen::VectorXd::Constant(count, 4.0 * M_PI / count);
  for (int i = 0; i < count; ++i) {
    const double t = 2.0 * M_PI * i / count;
    set.directions(i, a) = std::cos(t);
    set.directions(i, b) = std::sin(t);
  }
  return set;
}

std::string FormatRadius(double radius, double grip_force) {
  if (std::isinf(radius)) return "inf (open)";
  if (std::isnan(radius)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof(text), "%.4g", radius);
  std::string out = text;
  if (grip_force > 0.0) {
    std::snprintf(text, sizeof(text), " (%.4g N)", radius * grip_force);
    out += text;
  }
  return out;
}

Json ObjectPageData(const Json& plan, const std::string& file, const ReportParams& params) {
  // the object's name and mesh
  if (!plan.is_object()) throw InputError("a plan document must be a JSON object");
  const DocReader top("plan document");
  const Json& object = top.Get(plan, "", "object");
  const std::string name = top.String(object, "object.", "name");
  const DocReader r("object '" + name + "'");
  const std::string mesh_path = r.String(r.Get(object, "object.", "mesh"), "object.mesh.", "path");
  const Json& grasps = r.Get(plan, "", "grasps");
  if (!grasps.is_array() || grasps.empty()) {
    throw InputError(r.where() + ": the plan has no grasps (nothing to report)");
  }
  evaluator::ObjectModel model;
  try {
    CheckInputFile(mesh_path, "mesh");
    model = evaluator::BuildObjectModel(geometry::LoadMesh(mesh_path).mesh, mesh_path);
  } catch (const std::exception& e) {
    throw InputError(r.where() + ": cannot read mesh '" + mesh_path + "': " + e.what());
  }

  // the gripper and the evaluator as the plan used them
  const Json& gripper_json = r.Get(plan, "", "gripper");
  const planner::Gripper gripper = ParseGripperYaml(r.String(gripper_json, "gripper.", "yaml"),
                                                    r.where() + ": gripper.yaml", "");
  planner::GripperModel gripper_model;
  try {
    gripper_model = planner::BuildGripperModel(gripper);
  } catch (const std::invalid_argument& e) {
    throw InputError(r.where() + ": gripper.yaml: " + e.what());
  }
  const Json& params_json = r.Get(plan, "", "params");
  const PlanOptions options = PlanOptionsFromParams(params_json, r.where() + ": params");
  EvaluatorSettings settings;
  geometry::DirectionSet directions;
  try {
    settings = ParseEvaluatorOptions(options.evaluator);
    directions = BuildDirections(settings.directions, "directions");
  } catch (const InputError& e) {
    throw InputError(r.where() + ": params: " + e.what());
  }
  const double grip_force = gripper.grip_force;
  const bool draw_gripper = options.sampler != "contact_set";

  Json data;
  data["name"] = name;
  data["file"] = file;
  data["mesh_path"] = mesh_path;
  data["gripper"] = gripper.name();
  data["grip_force"] = grip_force > 0.0 ? Json(grip_force) : Json(nullptr);
  data["score"] = options.score;
  data["num_grasps"] = static_cast<int>(grasps.size());
  data["best_score"] = grasps[0].contains("score") ? grasps[0]["score"] : Json(nullptr);
  data["best_score_text"] = FormatRadius(MetricValue(grasps[0], "score", kInf),
                                         options.score == "min_radius" ? grip_force : 0.0);
  Json mesh;
  mesh["vertices"] = FlatPoints(model.mesh.vertices);
  Json triangles = Json::array();
  for (int f = 0; f < model.mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) triangles.push_back(model.mesh.triangles(f, k));
  }
  mesh["triangles"] = triangles;
  mesh["num_triangles"] = model.mesh.num_triangles();
  data["mesh"] = mesh;
  data["centroid"] = Point(model.p_OR);
  data["r_max"] = Rounded(model.r_max);

  // the top grasps: outline, contacts, approach, metrics
  Json shown = Json::array();
  const int count = std::min<int>(params.top, static_cast<int>(grasps.size()));
  std::vector<DocGrasp> doc_grasps;
  for (int i = 0; i < count; ++i) {
    const Json& g = grasps[i];
    const DocGrasp grasp = ReadGrasp(g, i, r);
    doc_grasps.push_back(grasp);
    Json out;
    out["rank"] = g.value("rank", i);
    out["score"] = g.contains("score") ? g["score"] : Json(nullptr);
    const Json metrics = g.contains("metrics") ? g["metrics"] : Json::object();
    Json m;
    for (const char* key : kMetricKeys)
      m[key] = metrics.contains(key) ? metrics[key] : Json(nullptr);
    out["metrics"] = m;
    Json text;
    text["min_radius"] = FormatRadius(MetricValue(metrics, "min_radius", kInf), grip_force);
    text["min_radius_exact"] =
        FormatRadius(MetricValue(metrics, "min_radius_exact", kInf), grip_force);
    out["text"] = text;
    out["width"] = g.contains("width") ? g["width"] : Json(nullptr);
    out["position"] = Point(grasp.X_OG.translation());
    const Eigen::Vector3d z_G = grasp.X_OG.linear().col(2);
    out["approach"] = Point(z_G);
    if (draw_gripper) {
      out["outline"] = GripperOutline(GripperShapesAt(gripper_model, grasp), grasp.X_OG);
      // the arrow ends at the grasp centre, coming along +z_G
      const Eigen::Vector3d tip = grasp.X_OG.translation();
      out["arrow"] = Json::array({Point(tip - 1.5 * model.r_max * z_G), Point(tip)});
    }
    Json contacts = Json::array();
    for (const evaluator::Contact& c : grasp.contacts) {
      contacts.push_back(Json::array({Point(c.p_OC), Point(c.n_C.normalized())}));
    }
    out["contacts"] = contacts;
    shown.push_back(out);
  }
  data["grasps"] = shown;
  data["draw_gripper"] = draw_gripper;

  // every grasp's scores, for the histograms
  Json histograms = Json::array();
  const std::pair<const char*, const char*> metrics[] = {
      {"min_radius_exact", "min_radius (exact minimum of S)"},
      {"volume", "volume (enclosed by S)"},
      {"epsilon", "epsilon (Ferrari-Canny)"}};
  for (const auto& [key, label] : metrics) {
    Json values = Json::array();
    for (const Json& g : grasps) {
      values.push_back(Rounded(MetricValue(g.value("metrics", Json::object()), key, kInf)));
    }
    Json h;
    h["metric"] = key;
    h["label"] = label;
    h["values"] = values;
    histograms.push_back(h);
  }
  data["histograms"] = histograms;
  data["bins"] = params.histogram_bins;

  // the best grasp's S over the document's directions, in full
  evaluator::EvalWorkspace workspace;
  evaluator::EvalRequest request;
  request.contacts = doc_grasps.front().contacts;
  request.directions = &directions;
  request.params = settings.params;
  request.params.compute_gws_volume = false;
  evaluator::EvalResult full;
  try {
    full = evaluator::Evaluate(model, workspace, request);
  } catch (const std::invalid_argument& e) {
    throw InputError(r.where() + ": grasps[0]: " + e.what());
  }
  const Eigen::VectorXd radius = SurfaceRadius(full, directions);
  Json surface;
  surface["status"] = evaluator::ToString(full.status);
  surface["directions"] = FlatPoints(directions.directions);
  Json surface_triangles = Json::array();
  for (int f = 0; f < directions.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) surface_triangles.push_back(directions.triangles(f, k));
  }
  surface["triangles"] = surface_triangles;
  Json radii = Json::array();
  for (Eigen::Index d = 0; d < radius.size(); ++d) radii.push_back(Rounded(radius(d)));
  surface["radius"] = radii;  // null where open
  surface["min_radius_text"] = FormatRadius(full.min_radius, grip_force);
  data["surface"] = surface;

  // the worst-case disturbance
  if (full.worst_vertex >= 0 && full.worst_vertex < model.mesh.num_vertices() &&
      full.worst_direction.norm() > 0.0) {
    Json worst;
    worst["vertex"] = full.worst_vertex;
    worst["point"] = Point(model.mesh.vertices.row(full.worst_vertex).transpose());
    worst["direction"] = Point(full.worst_direction.normalized());
    worst["value"] = Rounded(full.min_radius_exact);
    worst["text"] = FormatRadius(full.min_radius_exact, grip_force);
    data["worst"] = worst;
  } else {
    data["worst"] = nullptr;
  }

  // cross-sections of S in the xy, xz and yz planes, one evaluation of all three circles
  const int n = params.section_directions;
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const char* const plane_names[3] = {"xy", "xz", "yz"};
  geometry::DirectionSet circles;
  circles.directions.resize(3 * n, 3);
  circles.weights = Eigen::VectorXd::Constant(3 * n, 4.0 * M_PI / (3 * n));
  for (int p = 0; p < 3; ++p) {
    circles.directions.middleRows(p * n, n) =
        CircleDirections(planes[p][0], planes[p][1], n).directions;
  }
  request.directions = &circles;
  request.params.compute_exact = false;
  request.params.compute_volume = false;
  const evaluator::EvalResult section = evaluator::Evaluate(model, workspace, request);
  const Eigen::VectorXd section_radius = SurfaceRadius(section, circles);
  Json sections = Json::array();
  for (int p = 0; p < 3; ++p) {
    Json s;
    s["plane"] = plane_names[p];
    s["axes"] = Json::array({planes[p][0], planes[p][1]});
    Json values = Json::array();
    for (int i = 0; i < n && section_radius.size() == 3 * n; ++i) {
      values.push_back(Rounded(section_radius(p * n + i)));
    }
    s["radius"] = values;  // at angles 2 pi i / n; null where open
    double min_value = kInf;
    for (int i = 0; i < n && section_radius.size() == 3 * n; ++i) {
      min_value = std::min(min_value, section_radius(p * n + i));
    }
    s["min_text"] = FormatRadius(min_value, grip_force);
    sections.push_back(s);
  }
  data["sections"] = sections;
  return data;
}

std::string ObjectPageHtml(const Json& data) {
  const std::string title = "grasp report: " + data.value("name", std::string("object"));
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n";
  html += "<title>" + HtmlEscape(title) + "</title>\n";
  html += "<style>\n" + std::string(kReportCss) + "</style>\n</head>\n";
  html += "<body>\n" + std::string(kObjectPageBody);
  html +=
      "<script type=\"application/json\" id=\"report-data\">" + ScriptJson(data) + "</script>\n";
  html += "<script>\n" + std::string(kObjectPageScript) + "</script>\n</body>\n</html>\n";
  return html;
}

std::string IndexPageHtml(const std::vector<Json>& pages) {
  std::string rows;
  for (const Json& page : pages) {
    const std::string file = page.value("file", std::string()) + ".html";
    rows += "<tr><td>" + HtmlEscape(page.value("name", std::string())) + "</td><td>" +
            std::to_string(page.value("num_grasps", 0)) + "</td><td>" +
            HtmlEscape(page.value("score", std::string())) + " " +
            HtmlEscape(page.value("best_score_text", std::string())) + "</td><td><a href=\"" +
            HtmlEscape(file) + "\">" + HtmlEscape(file) + "</a></td></tr>\n";
  }
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n<title>grasp report</title>\n";
  html += "<style>\n" + std::string(kReportCss) + "</style>\n</head>\n<body>\n";
  html += "<h1>grasp report</h1>\n<table id=\"objects\" class=\"grasps\">\n";
  html +=
      "<thead><tr><th>object</th><th>grasps</th><th>best score</th><th>page</th></tr>"
      "</thead>\n<tbody>\n" +
      rows + "</tbody>\n</table>\n";
  html += "<script>\n" + std::string(kIndexPageScript) + "</script>\n</body>\n</html>\n";
  return html;
}

void WriteReport(const std::vector<Json>& plans, const std::string& out_dir,
                 const ReportParams& params) {
  if (params.top < 1) throw InputError("--top " + std::to_string(params.top) + ": must be >= 1");
  if (params.section_directions < 8) {
    throw InputError("section directions " + std::to_string(params.section_directions) +
                     ": must be >= 8");
  }
  if (params.histogram_bins < 1) throw InputError("histogram bins must be >= 1");
  if (plans.empty()) throw InputError("no plan to report");

  // the page names, then the output directory before any expensive work
  std::vector<std::string> object_names;
  for (const Json& plan : plans) {
    const bool named = plan.is_object() && plan.contains("object") && plan["object"].is_object() &&
                       plan["object"].contains("name") && plan["object"]["name"].is_string();
    object_names.push_back(named ? plan["object"]["name"].get<std::string>() : "object");
  }
  const std::vector<std::string> files = ReportFileNames(object_names);
  StagedDirectory out(out_dir);

  // one page per object, then the index
  std::vector<Json> pages;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    Json data = ObjectPageData(plans[i], files[i], params);
    out.Write(files[i] + ".html", ObjectPageHtml(data));
    // the index needs only the summary
    Json summary;
    for (const char* key : {"name", "file", "num_grasps", "score", "best_score_text"}) {
      summary[key] = data[key];
    }
    pages.push_back(summary);
  }
  out.Write("index.html", IndexPageHtml(pages));
  out.Commit();
}

}  // namespace grasp::apps
