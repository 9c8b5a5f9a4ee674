#include "io/database_records.h"

#include "io/input_error.h"
#include "io/plan_document.h"
#include "io/scores.h"

namespace grasp::io {

database::GraspRecord GraspRecordOf(const planner::PlannedGrasp& grasp,
                                    const planner::Gripper* gripper) {
  const planner::GraspCandidate& c = grasp.candidate;
  database::GraspRecord r;
  r.rank = grasp.rank;
  r.score = grasp.score;
  r.p_OG = c.X_OG.translation();
  r.q_OG_wxyz = QuaternionWxyz(c.X_OG);
  r.approach = c.X_OG.linear().col(2);
  r.width = c.width;
  r.draw = c.draw;
  r.num_contacts = static_cast<int>(c.contacts.size());
  const Json json = PlannedGraspToJson(grasp, gripper);
  r.contacts_json = json["contacts"].dump();
  r.grasp_json = json.dump();
  r.scores = ScoresOf(grasp.metrics);
  return r;
}

Json PlanDocumentOf(const database::StoredResult& stored) {
  try {
    Json doc = Json::parse(stored.result.plan_json);
    Json grasps = Json::array();
    for (const database::GraspRecord& g : stored.result.grasps) {
      grasps.push_back(Json::parse(g.grasp_json));
    }
    doc["grasps"] = grasps;
    return doc;
  } catch (const Json::exception& e) {
    throw InputError("object '" + stored.object.name + "': stored JSON is malformed (" +
                     std::string(e.what()) + ")");
  }
}

Json FailureOf(const database::StoredResult& stored) {
  Json out;
  out["object"]["name"] = stored.object.name;
  out["object"]["path"] = stored.object.path;
  out["object"]["content_hash"] = stored.object.content_hash;
  out["run"] = stored.run_id;
  out["status"] = database::ToString(stored.result.status);
  out["reason"] = stored.result.reason;
  out["seconds"] = Number(stored.result.seconds);
  return out;
}

std::vector<database::StoredResult> ReadCompletedResults(const std::string& path,
                                                         database::ResultFilter filter) {
  if (path.empty()) throw InputError("--db: no database file given");
  database::GraspDatabase db(path, database::OpenMode::kReadOnly);
  filter.include_failed = false;
  return db.ReadResults(filter);
}

}  // namespace grasp::io
