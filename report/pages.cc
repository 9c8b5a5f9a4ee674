#include "report/pages.h"

#include <cctype>
#include <set>

#include "io/html.h"
#include "io/input_error.h"
#include "io/staged_outputs.h"
#include "report/assets.h"

namespace grasp::report {
namespace {

using io::HtmlEscape;
using io::InputError;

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
  html += "<script>\n\n" + std::string(assets::kView3dScript) + "</script>\n";
  html += "<script>\n\n" + std::string(assets::kObjectPageScript) + "</script>\n</body>\n</html>\n";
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
  html += "<style>\n\n" + std::string(assets::kReportCss) + "</style>\n</head>\n<body>\n";
  html += "<h1>grasp report</h1>\n<table id=\"objects\" class=\"grasps\">\n";
  html +=
      "<thead><tr><th>object</th><th>grasps</th><th>best score</th><th>page</th></tr>"
      "</thead>\n<tbody>\n" +
      rows + "</tbody>\n</table>\n";
  html += "<script>\n\n" + std::string(assets::kIndexPageScript) + "</script>\n</body>\n</html>\n";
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
  staging.replaceable_if_holds = "index.html";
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
    pages.push_back(summary);
  }
  out.Write("index.html", IndexPageHtml(pages));
  out.Commit();
}

}  // namespace grasp::report
