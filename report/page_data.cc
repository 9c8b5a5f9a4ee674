#include "report/page_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include <Eigen/Geometry>

#include "common/assert.h"
#include "evaluator/evaluate.h"
#include "gripper/forward_kinematics.h"
#include "gripper/gripper_drawing.h"
#include "gripper/kinematic_gripper.h"
#include "gripper/tree_collision.h"
#include "io/document_reader.h"
#include "io/eval_json.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/mesh_list.h"
#include "io/object_loader.h"
#include "io/plan_config.h"
#include "io/plan_document.h"
#include "io/scene_file.h"
#include "io/scores.h"

namespace grasp::report {
namespace {

using io::InputError;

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

/// A number of a JSON object, or `fallback` when absent or not a number (null radii: +inf).
double NumberOr(const Json& object, const char* key, double fallback) {
  if (!object.is_object() || !object.contains(key)) return fallback;
  const Json& j = object[key];
  return j.is_number() ? j.get<double>() : fallback;
}

/// Triangles per gripper mesh at most, for drawing (SimplifyForDrawing).
constexpr int kMaxDrawnTriangles = 3000;

/// The meshes of the gripper drawings on a page, each once (simplified), and their parts.
class DrawingTable {
 public:
  explicit DrawingTable(const gripper::GripperModel& model) : model_(model), drawer_(model) {}

  /// The gripper it draws.
  const gripper::GripperModel& model() const { return model_; }

  /// The parts of the gripper at `grasp` in O: [mesh, contact (0 or 1), X_OP as 3 rows of 4].
  Json PartsAt(const planner::GraspCandidate& grasp) {
    Json parts = Json::array();
    for (const gripper::DrawnPart& part : drawer_.Draw(grasp)) {
      if (!part.mesh || part.mesh->num_triangles() == 0) continue;
      const auto [it, added] = index_.emplace(part.mesh.get(), static_cast<int>(meshes_.size()));
      if (added) meshes_.push_back(gripper::SimplifyForDrawing(part.mesh, kMaxDrawnTriangles));
      Json entry = Json::array({it->second, part.contact ? 1 : 0});
      const Eigen::Matrix4d X = (grasp.X_OG * part.X_GP).matrix();
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 4; ++j) entry.push_back(Rounded(X(i, j)));
      }
      parts.push_back(entry);
    }
    return parts;
  }

  /// Every mesh: {"vertices": flat, "triangles": flat}.
  Json Meshes() const {
    Json out = Json::array();
    for (const auto& mesh : meshes_) {
      Json m;
      m["vertices"] = FlatPoints(mesh->vertices);
      Json triangles = Json::array();
      for (int f = 0; f < mesh->num_triangles(); ++f) {
        for (int k = 0; k < 3; ++k) triangles.push_back(mesh->triangles(f, k));
      }
      m["triangles"] = triangles;
      out.push_back(m);
    }
    return out;
  }

 private:
  const gripper::GripperModel& model_;
  gripper::GripperDrawer drawer_;
  std::map<const geometry::TriangleMesh*, int> index_;
  std::vector<std::shared_ptr<const geometry::TriangleMesh>> meshes_;
};

/// A grasp's physics validation as the page draws it (its `validation`, as `grasp db query`
/// or `grasp report --validation` attach it), or null when it has none.
Json ValidationPoint(const Json& grasp, int rank) {
  if (!grasp.is_object() || !grasp.contains("validation") || !grasp["validation"].is_object()) {
    return nullptr;
  }
  const Json& v = grasp["validation"];
  auto number = [&](const char* key) {
    return v.contains(key) && v[key].is_number() ? Rounded(v[key].get<double>()) : Json(nullptr);
  };
  Json out;
  out["rank"] = rank;
  out["status"] = v.contains("status") && v["status"].is_string() ? v["status"] : Json("ok");
  out["hold_success"] =
      v.contains("hold_success") && v["hold_success"].is_boolean() && v["hold_success"].get<bool>();
  out["breaking_force"] = number("breaking_force");  // null: no slip up to the push limit
  out["predicted_force"] = number("predicted_force");
  out["force_ratio"] = number("force_ratio");
  // N, where the push stopped without slip: max_push grip forces
  Json limit = nullptr;
  if (v.contains("setup") && v["setup"].is_object()) {
    const Json& setup = v["setup"];
    const double grip = NumberOr(setup, "grip_force", 0.0);
    const double max_push =
        setup.contains("params") ? NumberOr(setup["params"], "max_push", 0.0) : 0.0;
    if (grip > 0.0 && max_push > 0.0) limit = Rounded(grip * max_push);
  }
  out["push_limit"] = limit;
  return out;
}

}  // namespace

std::string ObjectDisplayName(const std::string& name, const std::string& mesh_path) {
  if (!io::IsGenericMeshName(name) || std::filesystem::path(mesh_path).stem().string() != name) {
    return name;
  }
  return io::ObjectNameOf(mesh_path);
}

geometry::DirectionSet CircleDirections(int a, int b, int count) {
  GRASP_ASSERT(a >= 0 && a <= 2 && b >= 0 && b <= 2 && a != b && count >= 1);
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

std::vector<gripper::CollisionShape> GripperShapesAt(const gripper::GripperModel& model,
                                                     const planner::GraspCandidate& grasp) {
  const gripper::Gripper& gripper = model.gripper;
  if (gripper.kinematic) {
    // the collision geometry at the grasp's joints (the open joints when it has none)
    const gripper::KinematicGripper& k = *gripper.kinematic;
    const Eigen::VectorXd q = grasp.q.size() == k.tree().num_joints()
                                  ? grasp.q
                                  : gripper::JointValuesFromActuated(k.tree(), k.q_open);
    std::vector<gripper::CollisionShape> shapes;
    gripper::PoseCollisionShapes(k.collision, gripper::ComputeLinkPoses(k.tree(), q), k.X_GR,
                                 &shapes);
    return shapes;
  }
  if (gripper.kind == gripper::GripperKind::kParallelJaw) {
    return gripper::JawShapes(model, grasp.opening > 0.0 ? grasp.opening : grasp.width);
  }
  const gripper::MultiFingerParams& hand = gripper.hand;
  if (grasp.p_GTips.size() == hand.fingers.size()) return gripper::HandShapes(hand, grasp.p_GTips);
  std::vector<Eigen::Vector3d> p_GTips;
  for (const gripper::FingerParams& finger : hand.fingers) p_GTips.push_back(finger.p_GClosed);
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
  return gripper::HandShapes(hand, p_GTips);
}

Json GripperOutline(const std::vector<gripper::CollisionShape>& shapes,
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
  for (const gripper::CollisionShape& shape : shapes) {
    const Eigen::Isometry3d X_OS = X_OG * shape.X_GS;
    switch (shape.kind) {
      case gripper::ShapeKind::kBox:
        add_box(X_OS, -0.5 * shape.size, 0.5 * shape.size);
        break;
      case gripper::ShapeKind::kSphere: {
        Json sphere = Point(X_OS.translation());
        sphere.push_back(Rounded(shape.size.x()));
        spheres.push_back(sphere);
        break;
      }
      case gripper::ShapeKind::kCapsule: {
        const Eigen::Vector3d half(0.0, 0.0, 0.5 * shape.size.y());
        Json segment = Point(X_OS * (-half));
        for (const Json& v : Point(X_OS * half)) segment.push_back(v);
        segment.push_back(Rounded(shape.size.x()));
        segments.push_back(segment);
        break;
      }
      case gripper::ShapeKind::kCylinder: {
        // its bounding box: radius in x, length in y, axis along the shape's z
        const Eigen::Vector3d half(shape.size.x(), shape.size.x(), 0.5 * shape.size.y());
        add_box(X_OS, -half, half);
        break;
      }
      case gripper::ShapeKind::kMesh:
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

namespace {

/// The object's mesh for the page: flat vertices and triangles.
Json MeshData(const geometry::TriangleMesh& object_mesh) {
  Json mesh;
  mesh["vertices"] = FlatPoints(object_mesh.vertices);
  Json triangles = Json::array();
  for (int f = 0; f < object_mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) triangles.push_back(object_mesh.triangles(f, k));
  }
  mesh["triangles"] = triangles;
  mesh["num_triangles"] = object_mesh.num_triangles();
  return mesh;
}

/// One of the top grasps for the page: rank, scores, position and approach, its contacts, its
/// validation and, when `drawings` is given, the gripper's outline, parts and approach arrow.
Json ShownGrasp(const planner::PlannedGrasp& grasp, const Json& g,
                const evaluator::ObjectModel& model, double grip_force, DrawingTable* drawings) {
  const planner::GraspCandidate& c = grasp.candidate;
  Json out;
  out["rank"] = grasp.rank;
  out["score"] = g.contains("score") ? g["score"] : Json(nullptr);
  out["metrics"] = io::ScoresToJson(io::ScoresOf(grasp.metrics));
  Json text;
  text["min_radius"] = FormatRadius(grasp.metrics.min_radius, grip_force);
  text["min_radius_exact"] = FormatRadius(grasp.metrics.min_radius_exact, grip_force);
  out["text"] = text;
  out["width"] = g.contains("width") ? g["width"] : Json(nullptr);
  out["position"] = Point(c.X_OG.translation());
  const Eigen::Vector3d z_G = c.X_OG.linear().col(2);
  out["approach"] = Point(z_G);
  if (drawings != nullptr) {
    out["outline"] = GripperOutline(GripperShapesAt(drawings->model(), c), c.X_OG);
    out["parts"] = drawings->PartsAt(c);
    // the arrow ends at the grasp centre, coming along +z_G
    const Eigen::Vector3d tip = c.X_OG.translation();
    out["arrow"] = Json::array({Point(tip - 1.5 * model.r_max * z_G), Point(tip)});
  }
  Json contacts = Json::array();
  for (const evaluator::Contact& contact : c.contacts) {
    contacts.push_back(Json::array({Point(contact.p_OC), Point(contact.n_C.normalized())}));
  }
  out["contacts"] = contacts;
  out["validation"] = ValidationPoint(g, grasp.rank);
  return out;
}

/// Every grasp's physics validation, for the measured-against-predicted plot; null when none
/// was validated.
Json ValidationData(const io::DocumentNode& grasps,
                    const std::vector<planner::PlannedGrasp>& planned) {
  Json points = Json::array();
  int held = 0;
  for (std::size_t i = 0; i < grasps.Size(); ++i) {
    Json point = ValidationPoint(grasps.At(i).json(), planned[i].rank);
    if (point.is_null()) continue;
    held += point["hold_success"].get<bool>() ? 1 : 0;
    points.push_back(std::move(point));
  }
  if (points.empty()) return nullptr;
  Json validation;
  validation["points"] = points;
  validation["validated"] = static_cast<int>(points.size());
  validation["held"] = held;
  return validation;
}

/// Every grasp's scores, for the histograms.
Json Histograms(const std::vector<planner::PlannedGrasp>& planned) {
  Json histograms = Json::array();
  const std::pair<const char*, const char*> metrics[] = {
      {"min_radius_exact", "min_radius (exact minimum of S)"},
      {"volume", "volume (enclosed by S)"},
      {"epsilon", "epsilon (Ferrari-Canny)"}};
  for (const auto& [key, label] : metrics) {
    Json values = Json::array();
    for (const planner::PlannedGrasp& grasp : planned) {
      values.push_back(Rounded(NumberOr(io::ScoresToJson(io::ScoresOf(grasp.metrics)), key, kInf)));
    }
    Json h;
    h["metric"] = key;
    h["label"] = label;
    h["values"] = values;
    histograms.push_back(h);
  }
  return histograms;
}

/// The best grasp's S over the document's directions.
Json SurfaceData(const evaluator::EvalResult& full, const geometry::DirectionSet& directions,
                 double grip_force) {
  const Eigen::VectorXd radius = io::SurfaceRadius(full, directions);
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
  return surface;
}

/// The worst-case disturbance of the best grasp, null when S has none on the mesh.
Json WorstData(const evaluator::EvalResult& full, const evaluator::ObjectModel& model,
               double grip_force) {
  if (full.worst_vertex >= 0 && full.worst_vertex < model.mesh.num_vertices() &&
      full.worst_direction.norm() > 0.0) {
    Json worst;
    worst["vertex"] = full.worst_vertex;
    worst["point"] = Point(model.mesh.vertices.row(full.worst_vertex).transpose());
    worst["direction"] = Point(full.worst_direction.normalized());
    worst["value"] = Rounded(full.min_radius_exact);
    worst["text"] = FormatRadius(full.min_radius_exact, grip_force);
    return worst;
  }
  return nullptr;
}

/// Cross-sections of S in the xy, xz and yz planes (`n` directions each), one evaluation of
/// all three circles with `request` (the best grasp's).
Json Sections(const evaluator::ObjectModel& model, int n, double grip_force,
              evaluator::EvalWorkspace* workspace, evaluator::EvalRequest* request) {
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const char* const plane_names[3] = {"xy", "xz", "yz"};
  geometry::DirectionSet circles;
  circles.directions.resize(3 * n, 3);
  circles.weights = Eigen::VectorXd::Constant(3 * n, 4.0 * M_PI / (3 * n));
  for (int p = 0; p < 3; ++p) {
    circles.directions.middleRows(p * n, n) =
        CircleDirections(planes[p][0], planes[p][1], n).directions;
  }
  request->directions = &circles;
  request->params.compute_exact = false;
  request->params.compute_volume = false;
  const evaluator::EvalResult section = evaluator::Evaluate(model, *workspace, *request);
  const Eigen::VectorXd section_radius = io::SurfaceRadius(section, circles);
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
  return sections;
}

/// A scene plan's surroundings for the page, null without a scene: each obstacle's mesh in O
/// (MeshData) and the support [nx, ny, nz, d] in O (or null), from the scene file read again.
Json SceneData(const std::string& scene_path, const std::string& where) {
  if (scene_path.empty()) return nullptr;
  Json out;
  out["file"] = scene_path;
  Json obstacles = Json::array();
  std::optional<gripper::Plane> support;
  try {
    const io::SceneFile scene = io::ReadSceneFile(scene_path);
    for (const geometry::TriangleMesh& obstacle : io::ObstaclesInO(scene)) {
      obstacles.push_back(MeshData(obstacle));
    }
    support = io::SupportInO(scene);
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  out["obstacles"] = std::move(obstacles);
  out["support"] = support ? Json{support->normal.x(), support->normal.y(), support->normal.z(),
                                  support->offset}
                           : Json(nullptr);
  return out;
}

}  // namespace

Json ObjectPageData(const Json& plan, const std::string& file, const ReportParams& params) {
  // the object's name and mesh
  if (!plan.is_object()) throw InputError("a plan document must be a JSON object");
  const std::string name =
      io::DocumentNode(plan, "plan document").Get("object").Get("name").String();
  const std::string where = "object '" + name + "'";
  const io::DocumentNode doc(plan, where);
  const std::string mesh_path = doc.Get("object").Get("mesh").Get("path").String();
  const io::DocumentNode grasps = doc.Get("grasps");
  if (!grasps.IsArray() || grasps.Size() == 0) {
    throw InputError(where + ": the plan has no grasps (nothing to report)");
  }
  evaluator::ObjectModel model;
  try {
    model = io::LoadObject(mesh_path).model;
  } catch (const std::exception& e) {
    throw InputError(where + ": cannot read mesh '" + mesh_path + "': " + e.what());
  }

  // the gripper (with its visual meshes, for drawing) and the evaluator as the plan used them
  io::GripperLoadParams load;
  load.visual_meshes = true;
  const gripper::Gripper gripper = io::ParseGripperYaml(doc.Get("gripper").Get("yaml").String(),
                                                        where + ": gripper.yaml", "", load);
  gripper::GripperModel gripper_model;
  try {
    gripper_model = gripper::BuildGripperModel(gripper);
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": gripper.yaml: " + e.what());
  }
  const io::PlanSetup setup = io::PlanSetupFromJson(doc.Get("params").json(), where + ": params");
  const evaluator::EvalParams& eval = setup.params.eval;
  const geometry::DirectionSet directions = geometry::BuildDirectionSet(eval.directions);
  const double grip_force = gripper.grip_force;
  const bool draw_gripper = setup.params.sampler != planner::SamplerKind::kContactSet;
  const bool min_radius = setup.params.score == planner::ScoreKind::kMinRadius;

  Json data;
  data["name"] = ObjectDisplayName(name, mesh_path);
  data["file"] = file;
  data["mesh_path"] = mesh_path;
  data["gripper"] = gripper.name();
  data["grip_force"] = grip_force > 0.0 ? Json(grip_force) : Json(nullptr);
  data["score"] = planner::ToString(setup.params.score);
  data["num_grasps"] = static_cast<int>(grasps.Size());
  const Json& best = grasps.At(0).json();
  data["best_score"] = best.contains("score") ? best["score"] : Json(nullptr);
  data["best_score_text"] =
      FormatRadius(NumberOr(best, "score", kInf), min_radius ? grip_force : 0.0);
  data["mesh"] = MeshData(model.mesh);
  data["scene"] = SceneData(setup.scene, where);
  data["centroid"] = Point(model.p_OR);
  data["r_max"] = Rounded(model.r_max);

  // every grasp, read back into the planner's types
  std::vector<planner::PlannedGrasp> planned;
  for (std::size_t i = 0; i < grasps.Size(); ++i) {
    planned.push_back(io::PlannedGraspFromJson(grasps.At(i), static_cast<int>(i), &gripper));
  }

  // the top grasps: outline, drawn parts, contacts, approach, scores
  DrawingTable drawings(gripper_model);
  Json shown = Json::array();
  const int count = std::min<int>(params.top, static_cast<int>(planned.size()));
  for (int i = 0; i < count; ++i) {
    shown.push_back(ShownGrasp(planned[i], grasps.At(i).json(), model, grip_force,
                               draw_gripper ? &drawings : nullptr));
  }
  data["grasps"] = shown;
  data["draw_gripper"] = draw_gripper;
  data["gripper_meshes"] = drawings.Meshes();
  data["gripper_drawing"] = gripper::DrawingSource(gripper_model);
  data["validation"] = ValidationData(grasps, planned);
  data["histograms"] = Histograms(planned);
  data["bins"] = params.histogram_bins;

  // the best grasp's S over the document's directions, in full
  evaluator::EvalWorkspace workspace;
  evaluator::EvalRequest request;
  request.contacts = planned.front().candidate.contacts;
  request.directions = &directions;
  request.params = eval;
  request.params.compute_gws_volume = false;
  evaluator::EvalResult full;
  try {
    full = evaluator::Evaluate(model, workspace, request);
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": grasps[0]: " + e.what());
  }
  data["surface"] = SurfaceData(full, directions, grip_force);
  data["worst"] = WorstData(full, model, grip_force);
  data["sections"] = Sections(model, params.section_directions, grip_force, &workspace, &request);
  return data;
}

}  // namespace grasp::report
