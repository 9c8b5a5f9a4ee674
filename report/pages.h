#pragma once
/// @file
/// `grasp report` pages: self-contained HTML views of `grasp plan` documents (no external
/// assets: the CSS and script are inline, the data is embedded as JSON).

#include <cstdint>
#include <string>
#include <vector>

#include "io/json.h"
#include "report/page_data.h"

namespace grasp::report {

/// An object whose planning failed: listed in the index with its reason, without a page.
struct FailedObject {
  std::string name;
  std::string reason;
};

/// Writes `out_dir`/index.html (a table of the objects: name, grasps, best score, link; then
/// the `failures` with their reasons) and
/// one page per plan, `out_dir`/<ReportFileNames>.html. Each `plans` entry is one `grasp plan`
/// document (README.md lists its fields); object meshes are read from `object.mesh.path`.
/// The pages are written into a hidden directory beside `out_dir` and renamed into place at
/// the end, so a failure leaves nothing behind; an existing `out_dir` is replaced only when it
/// is empty or an earlier report (its `.grasp-report` marker and HTML pages, nothing else).
/// @throws std::invalid_argument "KEY VALUE: must be ..." for params out of their ranges
///         (ReportParams::Serialize), and io::InputError, one line naming the object and field,
///         as ObjectPageData, or for an output directory that cannot be written.
void WriteReport(const std::vector<Json>& plans, const std::string& out_dir,
                 const ReportParams& params, const std::vector<FailedObject>& failures = {});

/// What `grasp report --db` draws of a database: the plan documents of one run's completed
/// objects (io::PlanDocumentOf) and its failed objects.
struct DatabasePlans {
  std::vector<Json> plans;
  std::vector<FailedObject> failures;
};

/// The objects of `db` in run `run` (0: the only run) named `object` ("" = all).
/// @throws io::InputError naming the database for one that does not open, several runs when
///         `run` is 0, or no completed or failed object matching; database::DatabaseError for
///         a corrupt one.
DatabasePlans ReadDatabasePlans(const std::string& db, std::int64_t run, const std::string& object);

/// Page file names (without ".html") for object names, io::UniqueFileNames without directories
/// ("011_banana/textured" -> "011_banana_textured") and with "index" reserved.
std::vector<std::string> ReportFileNames(const std::vector<std::string>& object_names);

/// The object page for ObjectPageData's data.
std::string ObjectPageHtml(const Json& data);

/// The index page: one row per object page (the data of ObjectPageData), then one per failed
/// object (class "failed", its reason in place of the score). When any page has a
/// `validation`, a column "held in simulation" ("K of N", or "not simulated").
std::string IndexPageHtml(const std::vector<Json>& pages,
                          const std::vector<FailedObject>& failures = {});

}  // namespace grasp::report
