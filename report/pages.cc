#include "report/pages.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <string>

#include "database/grasp_database.h"
#include "io/database_records.h"
#include "io/file_names.h"
#include "io/html.h"
#include "io/input_error.h"
#include "io/staged_outputs.h"
#include "report/assets.h"
#include "report/report_params.h"

namespace grasp::report {
namespace {

using io::HtmlEscape;
using io::InputError;

/// The file that marks a directory as a report `grasp report` may replace.
constexpr const char* kReportMarker = ".grasp-report";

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

/// A directory `grasp report` wrote: its marker file and nothing but HTML pages besides.
bool IsReportDirectory(const std::string& directory) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(fs::path(directory) / kReportMarker, error)) return false;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const fs::path name = entry.path().filename();
    if (name != kReportMarker && !(entry.is_regular_file() && name.extension() == ".html")) {
      return false;
    }
  }
  return !error;
}

}  // namespace

std::vector<std::string> ReportFileNames(const std::vector<std::string>& object_names) {
  return io::UniqueFileNames(object_names, false, {"index"});
}

std::string ObjectPageHtml(const Json& data) {
  const std::string title = "grasp report: " + data.value("name", std::string("object"));
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n";
  html += "<title>" + HtmlEscape(title) + "</title>\n";
  html += "<style>\n\n" + std::string(assets::kReportCss) + "</style>\n</head>\n";
  html += "<body>\n\n" + std::string(assets::kObjectPageBody);
  html +=
      "<script type=\"application/json\" id=\"report-data\">" + ScriptJson(data) + "</script>\n";
  html += assets::Scene3dScripts();
  html += "<script>\n\n" + std::string(assets::kObjectPageScript) + "</script>\n</body>\n</html>\n";
  return html;
}

std::string IndexPageHtml(const std::vector<Json>& pages,
                          const std::vector<FailedObject>& failures) {
  // a column for the physics validations when any object has them
  const bool validated = std::any_of(pages.begin(), pages.end(), [](const Json& page) {
    return page.contains("validation") && page["validation"].is_object();
  });
  std::string rows;
  for (const Json& page : pages) {
    const std::string file = page.value("file", std::string()) + ".html";
    std::string held;
    if (validated) {
      const Json& v = page.contains("validation") ? page["validation"] : Json();
      held = "<td>" +
             (v.is_object() ? std::to_string(v.value("held", 0)) + " of " +
                                  std::to_string(v.value("validated", 0))
                            : std::string("not simulated")) +
             "</td>";
    }
    rows += "<tr><td>" + HtmlEscape(page.value("name", std::string())) + "</td><td>" +
            std::to_string(page.value("num_grasps", 0)) + "</td><td>" +
            HtmlEscape(page.value("score", std::string())) + " " +
            HtmlEscape(page.value("best_score_text", std::string())) + "</td>" + held +
            "<td><a href=\"" + HtmlEscape(file) + "\">" + HtmlEscape(file) + "</a></td></tr>\n";
  }
  for (const FailedObject& failure : failures) {
    rows += "<tr class=\"failed\"><td>" + HtmlEscape(failure.name) +
            "</td><td>0</td><td>failed: " + HtmlEscape(failure.reason) + "</td>" +
            (validated ? "<td></td>" : "") + "<td></td></tr>\n";
  }
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n<title>grasp report</title>\n";
  html += "<style>\n\n" + std::string(assets::kReportCss) + "</style>\n</head>\n<body>\n";
  html += "<h1>grasp report</h1>\n<table id=\"objects\" class=\"grasps\">\n";
  html += "<thead><tr><th>object</th><th>grasps</th><th>best score</th>" +
          std::string(validated ? "<th>held in simulation</th>" : "") +
          "<th>page</th></tr></thead>\n<tbody>\n" + rows + "</tbody>\n</table>\n";
  html += "<script>\n\n" + std::string(assets::kIndexPageScript) + "</script>\n</body>\n</html>\n";
  return html;
}

void WriteReport(const std::vector<Json>& plans, const std::string& out_dir,
                 const ReportParams& params, const std::vector<FailedObject>& failures) {
  ValidateFields(params);
  if (plans.empty() && failures.empty()) throw InputError("no plan to report");

  // the page names, then the output directory before any expensive work
  std::vector<std::string> object_names;
  for (const Json& plan : plans) {
    const bool named = plan.is_object() && plan.contains("object") && plan["object"].is_object() &&
                       plan["object"].contains("name") && plan["object"]["name"].is_string();
    const bool has_path =
        named && plan["object"].contains("mesh") && plan["object"]["mesh"].is_object() &&
        plan["object"]["mesh"].contains("path") && plan["object"]["mesh"]["path"].is_string();
    object_names.push_back(
        named ? ObjectDisplayName(plan["object"]["name"].get<std::string>(),
                                  has_path ? plan["object"]["mesh"]["path"].get<std::string>() : "")
              : "object");
  }
  const std::vector<std::string> files = ReportFileNames(object_names);
  io::StagedDirectoryParams staging;
  staging.replaceable = IsReportDirectory;
  staging.holds_what = "report";
  io::StagedDirectory out(out_dir, staging);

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
    if (data["validation"].is_object()) {
      summary["validation"]["held"] = data["validation"]["held"];
      summary["validation"]["validated"] = data["validation"]["validated"];
    }
    pages.push_back(summary);
  }
  out.Write("index.html", IndexPageHtml(pages, failures));
  out.Write(kReportMarker, "written by grasp report; the directory is replaced by the next one\n");
  out.Commit();
}

DatabasePlans ReadDatabasePlans(const std::string& db, std::int64_t run,
                                const std::string& object) {
  database::ResultFilter filter;
  if (run != 0) filter.run = run;
  if (!object.empty()) filter.object = object;
  if (db.empty()) throw io::InputError("--db: no database file given");
  const std::vector<database::StoredResult> results =
      database::GraspDatabase(db, database::OpenMode::kReadOnly).ReadResults(filter);
  std::set<std::int64_t> runs;
  for (const database::StoredResult& r : results) runs.insert(r.run_id);
  if (runs.size() > 1) {
    throw io::InputError("'" + db + "' holds " + std::to_string(runs.size()) +
                         " runs: pick one with --run ID (see 'grasp db stats')");
  }
  DatabasePlans out;
  for (const database::StoredResult& r : results) {
    if (r.result.status == database::ResultStatus::kDone) {
      out.plans.push_back(io::PlanDocumentOf(r));
    } else {
      out.failures.push_back({r.object.name, r.result.reason});
    }
  }
  if (out.plans.empty() && out.failures.empty()) {
    throw io::InputError("'" + db + "': no completed object" +
                         (object.empty() ? std::string() : " named '" + object + "'") +
                         (run ? " in run " + std::to_string(run) : std::string()));
  }
  return out;
}

}  // namespace grasp::report
