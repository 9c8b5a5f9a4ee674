#include "apps/report_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <set>

#include "apps/command_runner.h"
#include "database/grasp_database.h"
#include "io/database_records.h"
#include "io/document_reader.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/json.h"
#include "io/plan_document.h"
#include "report/pages.h"
#include "report/report_params.h"

namespace grasp::apps {
namespace {

constexpr const char* kCommand = "grasp report";

using io::InputError;
using io::Json;

/// Attaches the validations of `validation` (a `grasp validate` document) to the plan's grasps
/// by rank, each as `grasp db query` shows a stored one (with its object's `setup`).
void AttachValidations(const std::string& path, Json* plan) {
  const Json doc =
      io::ParseJson(io::ReadInputFile(path, "validation file"), "validation file '" + path + "'");
  const std::string where = "--validation '" + path + "'";
  if (!doc.is_object() || !doc.contains("objects") || !doc["objects"].is_array()) {
    throw InputError(where + ": not a 'grasp validate' document (no objects[])");
  }
  const std::string name = io::DocumentNode(*plan, "plan").Get("object").Get("name").String();
  const Json* entry = nullptr;
  for (const Json& object : doc["objects"]) {
    if (object.is_object() && object.value("name", std::string()) == name) entry = &object;
  }
  if (!entry || !(*entry).contains("validations") || !(*entry)["validations"].is_array()) {
    throw InputError(where + ": no validations of object '" + name + "'");
  }
  Json setup = *entry;
  setup.erase("validations");
  setup.erase("spearman");
  setup.erase("hold_success_rate");
  Json& grasps = (*plan)["grasps"];
  for (const Json& v : (*entry)["validations"]) {
    if (!v.is_object() || !v.contains("rank") || !v["rank"].is_number_integer()) {
      throw InputError(where + ": a validation without an integer rank");
    }
    const int rank = v["rank"].get<int>();
    bool found = false;
    for (Json& g : grasps) {
      if (g.is_object() && g.value("rank", -1) == rank) {
        g["validation"] = v;
        g["validation"]["setup"] = setup;
        found = true;
      }
    }
    if (!found) {
      throw InputError(where + ": validates grasp rank " + std::to_string(rank) +
                       ", which the plan does not have");
    }
  }
}

void Run(ReportCommandOptions& o) {
  if (o.out.empty()) throw InputError("--out: the directory name is empty");
  if (o.plan.empty() == o.db.empty()) throw InputError("give either --plan or --db");
  if (!o.plan.empty() && (o.run != 0 || !o.object.empty())) {
    throw InputError("--run and --object select from a --db");
  }
  if (!o.validation.empty() && o.plan.empty()) {
    throw InputError("--validation belongs to a --plan (a database stores its validations)");
  }
  std::vector<Json> plans;
  std::vector<report::FailedObject> failures;
  if (!o.plan.empty()) {
    Json plan = io::ReadPlanDocument(o.plan);
    // a relative mesh path that is not found from here may be relative to the plan's directory
    if (plan.contains("object") && plan["object"].contains("mesh") &&
        plan["object"]["mesh"].contains("path") && plan["object"]["mesh"]["path"].is_string()) {
      const std::filesystem::path mesh = plan["object"]["mesh"]["path"].get<std::string>();
      const std::filesystem::path beside = std::filesystem::path(o.plan).parent_path() / mesh;
      std::error_code ec;
      if (mesh.is_relative() && !std::filesystem::exists(mesh, ec) &&
          std::filesystem::exists(beside, ec)) {
        plan["object"]["mesh"]["path"] = beside.string();
      }
    }
    if (!o.validation.empty()) AttachValidations(o.validation, &plan);
    plans.push_back(plan);
  } else {
    // the objects of one run: a page per completed one, the failed ones in the index
    report::DatabasePlans stored = report::ReadDatabasePlans(o.db, o.run, o.object);
    plans = std::move(stored.plans);
    failures = std::move(stored.failures);
  }
  report::ReportParams params;
  o.report.Apply(&params);
  report::WriteReport(plans, o.out, params, failures);
  if (!o.quiet) {
    std::cout << "wrote " << o.out << "/index.html and " << plans.size() << " object page"
              << (plans.size() == 1 ? "" : "s")
              << (failures.empty() ? ""
                                   : " (" + std::to_string(failures.size()) +
                                         " failed objects listed in the index)")
              << std::endl;
  }
}

}  // namespace

CLI::App* AddReportCommand(CLI::App& app, ReportCommandOptions* o) {
  CLI::App* report = app.add_subcommand(
      "report",
      "Write self-contained HTML pages (no external files or network) for a plan or a grasp "
      "database: an index of "
      "the objects and one page per object with its mesh and top grasps in 3-D (drag to "
      "rotate) and front, side and top views, the best grasp's disturbance-force surface S "
      "(cross-sections and 3-D) and worst-case disturbance, score histograms and a table.");
  report->add_option("--plan", o->plan, "A plan document written by 'grasp plan --out FILE.json'.")
      ->type_name("FILE.json");
  report
      ->add_option("--db", o->db,
                   "A grasp database ('grasp db build'): a page per completed object of one run.")
      ->type_name("FILE");
  report
      ->add_option("--validation", o->validation,
                   "With --plan: its 'grasp validate --plan' results, shown beside the "
                   "grasps (a database's stored validations are shown without it).")
      ->type_name("FILE.json");
  report->add_option("--run", o->run, "With --db: the run (needed when it holds several).")
      ->type_name("ID");
  report->add_option("--object", o->object, "With --db: only this object.")->type_name("NAME");
  report
      ->add_option("--out", o->out,
                   "Output directory: DIR/index.html and DIR/<object>.html. It must be new, "
                   "empty or an earlier report (which is replaced).")
      ->type_name("DIR")
      ->required();
  o->report.Add(report, report::ReportParams{});
  report->add_flag("--quiet", o->quiet, "No summary line.");
  report->footer(
      "Give --plan or --db. The object mesh is read from the plan's object.mesh.path (a "
      "relative path from the working directory, else from the plan file's directory; a "
      "database stores absolute paths); the best grasp is evaluated again with the plan's "
      "params.\n"
      "The pages are written to a temporary directory and renamed into place only when the run "
      "succeeded.\n"
      "Exit codes: 0 success, 2 bad input or option, 1 internal error.\n"
      "Example: grasp report --plan can_grasps.json --out can_report\n"
      "Example: grasp report --db ycb.sqlite --out ycb_report");
  return report;
}

int RunReport(ReportCommandOptions& options) {
  return RunCommand(
      kCommand, options.quiet, [&](std::vector<std::string>*) { Run(options); }, "a smaller mesh?");
}

}  // namespace grasp::apps
