#include "io/plan_document.h"

#include <cmath>

#include "gripper/forward_kinematics.h"
#include "gripper/kinematic_gripper.h"
#include "io/contact_json.h"
#include "io/eval_json.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/input_file.h"

namespace grasp::io {

Eigen::Vector4d QuaternionWxyz(const Eigen::Isometry3d& X_OG) {
  Eigen::Quaterniond q(X_OG.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

namespace {

/// A 4 x 4 pose, row by row.
Json MatrixRows(const Eigen::Isometry3d& X) {
  Json matrix = Json::array();
  const Eigen::Matrix4d M = X.matrix();
  for (int i = 0; i < 4; ++i) matrix.push_back(Vector(M.row(i).transpose()));
  return matrix;
}

/// The non-fixed joints of q by name.
Json JointsByName(const gripper::KinematicTree& tree, const Eigen::VectorXd& q) {
  Json joints = Json::object();
  for (int j : gripper::NonFixedJoints(tree)) joints[tree.joints[j].name] = Number(q(j));
  return joints;
}

/// The full joint vector from joint values by name (the actuated ones are needed; mimics
/// follow them).
Eigen::VectorXd JointsFromNames(const gripper::KinematicTree& tree, const DocumentNode& node) {
  if (!node.IsObject()) node.Fail("must be a map of joint values by name, got " + node.Describe());
  Eigen::VectorXd q_a(tree.num_actuated());
  for (int a = 0; a < tree.num_actuated(); ++a) {
    const std::string& name = tree.joints[tree.actuated[a]].name;
    if (!node.Has(name)) node.Fail("joint '" + name + "' is missing");
    q_a(a) = node.Get(name).Number();
  }
  return gripper::JointValuesFromActuated(tree, q_a);
}

/// A grasp's robust scores (planner/robust_score.h).
Json RobustToJson(const planner::RobustScores& robust) {
  Json out;
  out["samples"] = robust.samples;
  out["touched"] = robust.touched;
  out["force_closure"] = robust.force_closure;
  out["min_radius"] = Number(robust.min_radius);
  out["epsilon"] = Number(robust.epsilon);
  out["min_radius_mean"] = Number(robust.min_radius_mean);
  out["epsilon_mean"] = Number(robust.epsilon_mean);
  return out;
}

/// Reads RobustToJson's object.
planner::RobustScores RobustFromJson(const DocumentNode& node) {
  planner::RobustScores robust;
  robust.samples = node.Get("samples").Int();
  robust.touched = node.Get("touched").Int();
  robust.force_closure = node.Get("force_closure").Int();
  robust.min_radius = node.Get("min_radius").Number();
  robust.epsilon = node.Get("epsilon").Number();
  robust.min_radius_mean = node.Get("min_radius_mean").Number();
  robust.epsilon_mean = node.Get("epsilon_mean").Number();
  return robust;
}

}  // namespace

Eigen::Isometry3d MatrixFromRows(const DocumentNode& matrix) {
  if (matrix.Size("4 rows") != 4) matrix.Fail("must be 4 rows");
  Eigen::Matrix4d X;
  for (int i = 0; i < 4; ++i) {
    const std::vector<double> row = matrix.At(i).Numbers(4);
    for (int j = 0; j < 4; ++j) X(i, j) = row[j];
  }
  Eigen::Isometry3d pose;
  pose.matrix() = X;
  return pose;
}

Json PlannedGraspToJson(const planner::PlannedGrasp& grasp, const gripper::Gripper* gripper) {
  const planner::GraspCandidate& c = grasp.candidate;
  const gripper::KinematicGripper* kinematic =
      gripper != nullptr && gripper->kinematic && c.q.size() > 0 ? gripper->kinematic.get()
                                                                 : nullptr;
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
  pose["quaternion_wxyz"] = Vector(QuaternionWxyz(c.X_OG));
  out["pose"] = pose;
  out["width"] = Number(c.width);
  out["opening"] = c.opening > 0.0 ? Json(c.opening) : Json(nullptr);
  out["approach"] = Vector(c.X_OG.linear().col(2));
  out["draw"] = c.draw;
  // hands: the fingertip centres in G, as checked for collision
  Json tips = Json::array();
  for (const Eigen::Vector3d& p_GT : c.p_GTips) tips.push_back(Vector(p_GT));
  out["fingertips"] = tips;
  // URDF grippers: the joints at the grasp and before closing, the palm and pre-grasp poses
  if (kinematic) {
    const gripper::KinematicTree& tree = kinematic->tree();
    out["joints"] = JointsByName(tree, c.q);
    out["open_joints"] = JointsByName(tree, c.q_open);
    out["root_pose"] = MatrixRows(c.X_OG * kinematic->X_GRoot);
    out["pregrasp_pose"] = MatrixRows(c.X_OGPregrasp);
  }
  Json contacts = Json::array();
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const evaluator::Contact& contact = c.contacts[i];
    Json j = ContactToJson(contact);
    if (kinematic && i < c.contact_links.size() && c.contact_links[i] >= 0) {
      j["link"] = kinematic->tree().links[c.contact_links[i]].name;
    }
    contacts.push_back(j);
  }
  out["contacts"] = contacts;
  out["robust"] = grasp.robust ? RobustToJson(*grasp.robust) : Json(nullptr);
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
  out["pruned"] = s.pruned;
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

Json PlanDocument(const PlanDocumentInput& input, const planner::PlanResult& plan) {
  Json doc;
  doc["grasp_version"] = input.version;
  Json object;
  object["name"] = input.object_name;
  object["mesh"] = input.mesh;
  doc["object"] = object;
  const gripper::Gripper& gripper = *input.gripper;
  Json gripper_json;
  gripper_json["name"] = gripper.name();
  gripper_json["type"] = gripper::ToString(gripper.kind);
  gripper_json["source"] = input.gripper_source;
  gripper_json["max_span"] = gripper::MaxSpan(gripper);
  // N; null when not configured
  gripper_json["grip_force"] = gripper.grip_force > 0.0 ? Json(gripper.grip_force) : Json(nullptr);
  if (gripper.kinematic) gripper_json["urdf"] = gripper.kinematic->params.urdf;
  gripper_json["yaml"] = GripperToYaml(gripper);
  doc["gripper"] = gripper_json;
  doc["params"] = input.params;
  doc["stats"] = PlanStatsToJson(plan.stats);
  Json grasps = Json::array();
  for (const planner::PlannedGrasp& g : plan.grasps) {
    grasps.push_back(PlannedGraspToJson(g, &gripper));
  }
  doc["grasps"] = grasps;
  return doc;
}

Json PoseDocument(const PlanDocumentInput& input, const PoseSource& source,
                  const planner::PoseResult& poses) {
  planner::PlanResult plan;
  plan.stats = poses.stats;
  std::vector<const planner::PoseGrasp*> rejected;
  for (const planner::PoseGrasp& g : poses.grasps) {
    if (g.evaluated()) {
      plan.grasps.push_back(g.grasp);
    } else {
      rejected.push_back(&g);
    }
  }
  Json doc = PlanDocument(input, plan);
  Json source_json;
  source_json["poses"] = source.path;
  source_json["format"] = source.format;
  source_json["frame"] = source.frame;
  source_json["tcp_offset"] = source.tcp_offset;
  doc["source"] = source_json;
  std::size_t k = 0;
  for (const planner::PoseGrasp& g : poses.grasps) {
    if (!g.evaluated()) continue;
    doc["grasps"][k++]["status"] = g.rejection ? planner::ToString(*g.rejection) : "ok";
  }
  Json rejected_json = Json::array();
  for (const planner::PoseGrasp* g : rejected) {
    Json entry;
    entry["rank"] = g->grasp.rank;
    entry["status"] = planner::ToString(*g->rejection);
    entry["pose"] = PlannedGraspToJson(g->grasp)["pose"];
    rejected_json.push_back(std::move(entry));
  }
  doc["rejected_poses"] = std::move(rejected_json);
  return doc;
}

Json ReadPlanDocument(const std::string& path) {
  const std::string text = ReadInputFile(path, "plan file");
  Json doc = ParseJson(text, "plan file '" + path + "'");
  if (!doc.is_object()) {
    throw InputError("plan file '" + path + "' must hold a JSON object (a grasp plan document)");
  }
  return doc;
}

planner::PlannedGrasp PlannedGraspFromJson(const DocumentNode& g, int fallback_rank,
                                           const gripper::Gripper* gripper) {
  planner::PlannedGrasp grasp;
  planner::GraspCandidate& c = grasp.candidate;
  grasp.rank = g.Has("rank") ? g.Get("rank").Int() : fallback_rank;
  if (const auto score = g.Find("score"); score && !score->IsNull()) grasp.score = score->Number();

  // the pose
  c.X_OG = MatrixFromRows(g.Get("pose").Get("matrix"));

  // the jaw's opening (or its width in documents without one), the draw and the fingertips
  if (const auto width = g.Find("width"); width && width->json().is_number()) {
    c.width = width->Number();
  }
  if (const auto opening = g.Find("opening"); opening && opening->json().is_number()) {
    c.opening = opening->Number();
  }
  if (const auto draw = g.Find("draw"); draw && draw->json().is_number_integer()) {
    c.draw = draw->Int();
  }
  if (const auto tips = g.Find("fingertips"); tips && tips->IsArray()) {
    for (std::size_t t = 0; t < tips->Size(); ++t) c.p_GTips.push_back(tips->At(t).Vector3());
  }

  // URDF grippers: the joints and poses
  const gripper::KinematicGripper* kinematic =
      gripper != nullptr && gripper->kinematic ? gripper->kinematic.get() : nullptr;
  if (kinematic && g.Has("joints")) {
    c.q = JointsFromNames(kinematic->tree(), g.Get("joints"));
    c.q_open =
        g.Has("open_joints") ? JointsFromNames(kinematic->tree(), g.Get("open_joints")) : c.q;
    if (const auto pregrasp = g.Find("pregrasp_pose")) c.X_OGPregrasp = MatrixFromRows(*pregrasp);
  }

  // the contacts
  const DocumentNode contacts = g.Get("contacts");
  if (contacts.Size("a non-empty list") == 0) contacts.Fail("must be a non-empty list");
  for (std::size_t i = 0; i < contacts.Size(); ++i) {
    const DocumentNode node = contacts.At(i);
    c.contacts.push_back(ContactFromJson(node));
    if (kinematic && c.q.size() > 0) {
      int link = -1;
      if (const auto name = node.Find("link")) {
        link = gripper::FindLink(kinematic->tree(), name->String());
        if (link < 0) name->Fail("no link '" + name->String() + "' in the gripper's URDF");
      }
      c.contact_links.push_back(link);
    }
  }
  if (const auto metrics = g.Find("metrics"); metrics && metrics->IsObject()) {
    grasp.metrics = MetricsFromJson(*metrics);
  }
  if (const auto robust = g.Find("robust"); robust && robust->IsObject()) {
    grasp.robust = RobustFromJson(*robust);
  }
  return grasp;
}

}  // namespace grasp::io
