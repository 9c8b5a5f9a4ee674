#pragma once
/// @file
/// The inline CSS, HTML skeleton and scripts of the `grasp report` pages (apps/report.cc
/// fills in the data).

namespace grasp::apps {

/// The style sheet of every page.
extern const char* const kReportCss;

/// The body of an object page, up to its data and script: headings, canvases, SVG holders,
/// the grasp selector and the table.
extern const char* const kObjectPageBody;

/// The object page's script: reads the JSON in #report-data and draws the views, the
/// cross-sections of S, the histograms and the table; records what it drew in data-*
/// attributes (data-triangles, data-grasps, data-contacts, data-points, data-bars, data-rows)
/// and sets document.body.dataset.ready = "1" when done.
extern const char* const kObjectPageScript;

/// The index page's script: records its rows (data-rows) and sets the ready flag.
extern const char* const kIndexPageScript;

}  // namespace grasp::apps
