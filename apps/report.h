#pragma once
/// @file
/// `grasp report` pages: self-contained HTML views of `grasp plan` documents (no external
/// assets: the CSS and script are inline, the data is embedded as JSON).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "apps/json_io.h"
#include "geometry/sphere_directions.h"

namespace grasp::apps {

/// What the pages show.
struct ReportParams {
  int top = 10;                  ///< grasps drawn and tabulated per object, best first, >= 1
  int section_directions = 360;  ///< directions per cross-section circle of S, >= 8
  int histogram_bins = 12;       ///< bars per score histogram, >= 1
};

/// Writes `out_dir`/index.html (a table of the objects: name, grasps, best score, link) and
/// one page per plan, `out_dir`/<ReportFileNames>.html. Each `plans` entry is one `grasp plan`
/// document (README.md lists its fields); object meshes are read from `object.mesh.path`.
/// The pages are written into a hidden directory beside `out_dir` and renamed into place at
/// the end, so a failure leaves nothing behind; an existing `out_dir` is replaced only when it
/// is empty or holds a report (an index.html).
/// @throws InputError (apps/option_parsing.h), one line naming the object and field, for a
///         document without grasps or a field it needs, a mesh that cannot be read, a gripper
///         that does not parse, or an output directory that cannot be written.
void WriteReport(const std::vector<Json>& plans, const std::string& out_dir,
                 const ReportParams& params);

/// Page file names (without ".html") for object names: characters other than letters,
/// digits, '-', '_' and '.' become '_' ("011_banana/textured" -> "011_banana_textured"), a
/// leading '.' or an empty name gets "object" in front, "index" is reserved, and names that
/// clash (ignoring case) get "_2", "_3", ... . Same order as the input.
std::vector<std::string> ReportFileNames(const std::vector<std::string>& object_names);

/// `count` unit directions on the circle of the object-frame plane spanned by axes `a` and
/// `b` (0 = x, 1 = y, 2 = z): u_i = cos(t_i) e_a + sin(t_i) e_b, t_i = 2 pi i / count; equal
/// weights summing to 4 pi, no triangles (for S only, not its volume).
/// @pre 0 <= a, b <= 2, a != b, count >= 1.
geometry::DirectionSet CircleDirections(int a, int b, int count);

/// A radius of S (units of the total grip normal force) as text, 4 significant digits, with
/// newtons when the grip force (N) is configured (> 0): "0.4213 (29.49 N)"; "inf (open)" when
/// infinite.
std::string FormatRadius(double radius, double grip_force);

/// The data one object page draws: the mesh, the top grasps' gripper outlines, contacts and
/// approach arrows, the best grasp's S (cross-sections in the xy, xz and yz planes and over
/// the document's direction set) re-evaluated with the document's `params`, its worst-case
/// disturbance, and the metrics of every grasp. `file` is the page's file name.
/// @throws InputError as WriteReport.
Json ObjectPageData(const Json& plan, const std::string& file, const ReportParams& params);

/// The object page for ObjectPageData's data.
std::string ObjectPageHtml(const Json& data);

/// The index page: one row per object page (the data of ObjectPageData).
std::string IndexPageHtml(const std::vector<Json>& pages);

}  // namespace grasp::apps
