#include "apps/plan_output.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "apps/gripper_config.h"

namespace grasp::apps {
namespace {

/// The pose's rotation as a unit quaternion with w >= 0.
Eigen::Quaterniond CanonicalQuaternion(const Eigen::Isometry3d& X_OG) {
  Eigen::Quaterniond q(X_OG.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

/// Shortest text that reads back exactly; "" for non-finite values (an empty CSV field).
std::string CsvNumber(double value) {
  if (!std::isfinite(value)) return std::isinf(value) ? (value > 0 ? "inf" : "-inf") : "";
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

Json PlannedGraspToJson(const planner::PlannedGrasp& grasp) {
  const planner::GraspCandidate& c = grasp.candidate;
  Json out;
  out["rank"] = grasp.rank;
  out["score"] = Number(grasp.score);
  out["metrics"] = MetricsToJson(grasp.metrics, static_cast<int>(c.contacts.size()));
  Json pose;
  Json matrix = Json::array();
  const Eigen::Matrix4d X = c.X_OG.matrix();
  for (int i = 0; i < 4; ++i) matrix.push_back(Vector(X.row(i).transpose()));
  pose["matrix"] = matrix;
  pose["position"] = Vector(c.X_OG.translation());
  const Eigen::Quaterniond q = CanonicalQuaternion(c.X_OG);
  pose["quaternion_wxyz"] = Vector(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  out["pose"] = pose;
  out["width"] = Number(c.width);
  out["opening"] = c.opening > 0.0 ? Json(c.opening) : Json(nullptr);
  out["approach"] = Vector(c.X_OG.linear().col(2));
  out["draw"] = c.draw;
  // hands: the fingertip centres in G, as checked for collision
  Json tips = Json::array();
  for (const Eigen::Vector3d& p_GT : c.p_GTips) tips.push_back(Vector(p_GT));
  out["fingertips"] = tips;
  Json contacts = Json::array();
  for (const evaluator::Contact& contact : c.contacts) {
    Json j;
    j["position"] = Vector(contact.p_OC);
    j["normal"] = Vector(contact.n_C);
    j["tangent"] = Vector(contact.t_C);
    contacts.push_back(j);
  }
  out["contacts"] = contacts;
  return out;
}

Json PlanStatsToJson(const planner::PlanStats& s) {
  Json out;
  out["draws"] = s.draws;
  out["candidates"] = s.candidates;
  out["collision_free"] = s.collision_free;
  out["force_closure"] = s.force_closure;
  out["scored"] = s.scored;
  out["duplicates"] = s.duplicates;
  out["seconds"] = s.seconds;
  out["search_seconds"] = s.search_seconds;
  out["final_seconds"] = s.final_seconds;
  out["first_force_closure_seconds"] =
      s.first_force_closure_seconds >= 0.0 ? Json(s.first_force_closure_seconds) : Json(nullptr);
  out["candidates_per_second"] =
      s.search_seconds > 0.0 ? Json(s.candidates / s.search_seconds) : Json(nullptr);
  out["evaluated_per_second"] =
      s.search_seconds > 0.0 ? Json(s.collision_free / s.search_seconds) : Json(nullptr);
  Json rejections;
  for (int i = 0; i < planner::kNumRejections; ++i) {
    rejections[planner::ToString(static_cast<planner::Rejection>(i))] = s.rejections[i];
  }
  out["rejections"] = rejections;
  Json cpu;
  cpu["sampling"] = s.sampling_seconds;
  cpu["collision"] = s.collision_seconds;
  cpu["hull"] = s.hull_seconds;
  cpu["scores"] = s.score_seconds;
  out["cpu_seconds"] = cpu;
  return out;
}

std::string PlanCsvHeader() {
  return "rank,score,status,force_closure,min_radius_exact,min_radius,volume,epsilon,gws_volume,"
         "num_contacts,width,x,y,z,qw,qx,qy,qz,approach_x,approach_y,approach_z,draw";
}

database::GraspRecord GraspRecordOf(const planner::PlannedGrasp& grasp) {
  const planner::GraspCandidate& c = grasp.candidate;
  const evaluator::EvalResult& m = grasp.metrics;
  database::GraspRecord r;
  r.rank = grasp.rank;
  r.score = grasp.score;
  r.p_OG = c.X_OG.translation();
  const Eigen::Quaterniond q = CanonicalQuaternion(c.X_OG);
  r.q_OG_wxyz = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  r.approach = c.X_OG.linear().col(2);
  r.width = c.width;
  r.draw = c.draw;
  r.num_contacts = static_cast<int>(c.contacts.size());
  const Json json = PlannedGraspToJson(grasp);
  r.contacts_json = json["contacts"].dump();
  r.grasp_json = json.dump();
  r.metrics.status = evaluator::ToString(m.status);
  r.metrics.force_closure = m.force_closure;
  r.metrics.offset_resistible = m.offset_resistible;
  r.metrics.closed = m.closed;
  r.metrics.num_hyperplanes = m.num_hyperplanes;
  r.metrics.epsilon = m.epsilon;
  r.metrics.gws_volume = m.gws_volume;
  r.metrics.min_radius = m.min_radius;
  r.metrics.min_radius_exact = m.min_radius_exact;
  r.metrics.volume = m.volume;
  return r;
}

std::string GraspCsvRow(const database::GraspRecord& g) {
  const database::GraspMetrics& m = g.metrics;
  std::ostringstream out;
  out << g.rank << "," << CsvNumber(g.score) << "," << m.status << ","
      << (m.force_closure ? "true" : "false") << "," << CsvNumber(m.min_radius_exact) << ","
      << CsvNumber(m.min_radius) << "," << CsvNumber(m.volume) << "," << CsvNumber(m.epsilon) << ","
      << CsvNumber(m.gws_volume) << "," << g.num_contacts << "," << CsvNumber(g.width);
  for (int k = 0; k < 3; ++k) out << "," << CsvNumber(g.p_OG(k));
  for (int k = 0; k < 4; ++k) out << "," << CsvNumber(g.q_OG_wxyz(k));
  for (int k = 0; k < 3; ++k) out << "," << CsvNumber(g.approach(k));
  out << "," << g.draw;
  return out.str();
}

std::string PlanToCsv(const planner::PlanResult& plan) {
  std::string out = PlanCsvHeader() + "\n";
  for (const planner::PlannedGrasp& g : plan.grasps) out += GraspCsvRow(GraspRecordOf(g)) + "\n";
  return out;
}

Json PlanDocument(const PlanDocumentInput& input, const planner::PlanResult& plan) {
  Json doc;
  doc["grasp_version"] = input.version;
  Json object;
  object["name"] = input.object_name;
  object["mesh"] = input.mesh;
  doc["object"] = object;
  const planner::Gripper& gripper = input.settings->gripper;
  Json gripper_json;
  gripper_json["name"] = gripper.name();
  gripper_json["type"] = planner::ToString(gripper.kind);
  gripper_json["source"] = input.options->gripper;
  gripper_json["max_span"] = planner::MaxSpan(gripper);
  // N; null when not configured
  gripper_json["grip_force"] = gripper.grip_force > 0.0 ? Json(gripper.grip_force) : Json(nullptr);
  gripper_json["yaml"] = GripperToYaml(gripper);
  doc["gripper"] = gripper_json;
  doc["params"] = input.params;
  doc["stats"] = PlanStatsToJson(plan.stats);
  Json grasps = Json::array();
  for (const planner::PlannedGrasp& g : plan.grasps) grasps.push_back(PlannedGraspToJson(g));
  doc["grasps"] = grasps;
  return doc;
}

}  // namespace grasp::apps
