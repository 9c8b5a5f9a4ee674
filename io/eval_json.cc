#include "io/eval_json.h"

#include <cmath>
#include <limits>

namespace grasp::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A number field, null as +infinity.
void ReadNumber(const DocumentNode& metrics, const char* key, double* value) {
  if (const auto node = metrics.Find(key)) *value = node->IsNull() ? kInf : node->Number();
}

/// A status or volume method by its text.
template <typename E>
void ReadChoice(const DocumentNode& metrics, const char* key, std::initializer_list<E> values,
                E* value) {
  const auto node = metrics.Find(key);
  if (!node) return;
  const std::string text = node->String();
  for (E candidate : values) {
    if (text == evaluator::ToString(candidate)) {
      *value = candidate;
      return;
    }
  }
  node->Fail("unknown value '" + text + "'");
}

}  // namespace

Json MetricsToJson(const evaluator::EvalResult& result, int num_contacts) {
  Json out;
  out["status"] = ToString(result.status);
  if (!result.message.empty()) out["message"] = result.message;
  out["num_contacts"] = num_contacts;
  out["force_closure"] = result.force_closure;
  out["offset_resistible"] = result.offset_resistible;
  out["num_hyperplanes"] = result.num_hyperplanes;
  out["epsilon"] = Number(result.epsilon);
  out["torque_scale"] = Number(result.torque_scale);
  out["gws_volume"] = Number(result.gws_volume);
  out["min_radius"] = Number(result.min_radius);
  out["min_radius_exact"] = Number(result.min_radius_exact);
  const bool has_worst = result.worst_direction.allFinite() && result.worst_direction.norm() > 0;
  out["worst_direction"] = has_worst ? Vector(result.worst_direction) : Json(nullptr);
  out["worst_vertex"] = result.worst_vertex >= 0 ? Json(result.worst_vertex) : Json(nullptr);
  out["closed"] = result.closed;
  out["volume"] = Number(result.volume);
  out["volume_method"] = ToString(result.volume_method);
  out["num_directions"] = result.num_directions;
  out["num_vertices"] = result.num_vertices;
  out["centroid"] = Vector(result.centroid);
  return out;
}

evaluator::EvalResult MetricsFromJson(const DocumentNode& metrics) {
  using evaluator::EvalStatus;
  using evaluator::VolumeMethod;
  evaluator::EvalResult r;
  metrics.Keys();  // an object
  ReadChoice(metrics, "status",
             {EvalStatus::kOk, EvalStatus::kWrenchSetFlat, EvalStatus::kHullFailed,
              EvalStatus::kOffsetNotResistible},
             &r.status);
  if (const auto node = metrics.Find("message")) r.message = node->String();
  if (const auto node = metrics.Find("force_closure")) r.force_closure = node->Bool();
  if (const auto node = metrics.Find("offset_resistible")) r.offset_resistible = node->Bool();
  if (const auto node = metrics.Find("num_hyperplanes")) r.num_hyperplanes = node->Int();
  ReadNumber(metrics, "epsilon", &r.epsilon);
  ReadNumber(metrics, "torque_scale", &r.torque_scale);
  ReadNumber(metrics, "gws_volume", &r.gws_volume);
  ReadNumber(metrics, "min_radius", &r.min_radius);
  ReadNumber(metrics, "min_radius_exact", &r.min_radius_exact);
  if (const auto node = metrics.Find("worst_direction"); node && !node->IsNull()) {
    r.worst_direction = node->Vector3();
  }
  if (const auto node = metrics.Find("worst_vertex"); node && !node->IsNull()) {
    r.worst_vertex = node->Int();
  }
  if (const auto node = metrics.Find("closed")) r.closed = node->Bool();
  ReadNumber(metrics, "volume", &r.volume);
  ReadChoice(metrics, "volume_method",
             {VolumeMethod::kNone, VolumeMethod::kExact, VolumeMethod::kQuadrature},
             &r.volume_method);
  if (const auto node = metrics.Find("num_directions")) r.num_directions = node->Int();
  if (const auto node = metrics.Find("num_vertices")) r.num_vertices = node->Int();
  if (const auto node = metrics.Find("centroid")) r.centroid = node->Vector3();
  return r;
}

Json ResultToJson(const evaluator::EvalResult& result, const GraspInput& grasp,
                  const geometry::DirectionSet& directions, const Eigen::VectorXd& radius) {
  Json out;
  if (!grasp.name.empty()) out["name"] = grasp.name;
  const Json metrics = MetricsToJson(result, static_cast<int>(grasp.contacts.size()));
  for (auto it = metrics.begin(); it != metrics.end(); ++it) out[it.key()] = it.value();
  Json surface;
  Json dirs = Json::array();
  for (int i = 0; i < directions.size(); ++i) {
    dirs.push_back(Vector(directions.directions.row(i).transpose()));
  }
  surface["directions"] = dirs;
  surface["radius"] = Vector(radius);
  out["surface"] = surface;
  return out;
}

Eigen::VectorXd SurfaceRadius(const evaluator::EvalResult& result,
                              const geometry::DirectionSet& directions) {
  if (result.surface.radius.size() == directions.size()) return result.surface.radius;
  if (result.status == evaluator::EvalStatus::kWrenchSetFlat ||
      result.status == evaluator::EvalStatus::kOffsetNotResistible) {
    return Eigen::VectorXd::Zero(directions.size());
  }
  return Eigen::VectorXd();
}

}  // namespace grasp::io
