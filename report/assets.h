#pragma once
/// @file
/// The report pages' assets, embedded at build time from report/assets/ (embed_assets.cmake).

namespace grasp::report::assets {

/// report.css: the style sheet of every page.
extern const char kReportCss[];

/// object_page.html: the body of an object page up to its data and script: headings,
/// canvases, SVG holders, the grasp selector and the table.
extern const char kObjectPageBody[];

/// view3d.js: the 3-D views shared by the pages (GraspView: rotations, the painter's renderer,
/// data-* records, drag to rotate, overlapping SVG labels).
extern const char kView3dScript[];

/// object_page.js: reads the JSON in #report-data and draws the views, the cross-sections of S,
/// the histograms and the table; records what it drew in data-* attributes (data-triangles,
/// data-grasps, data-contacts, data-points, data-bars, data-rows) and sets
/// document.body.dataset.ready = "1" when done.
extern const char kObjectPageScript[];

/// index_page.js: records the index's rows (data-rows) and sets the ready flag.
extern const char kIndexPageScript[];

/// gripper_page.html: the body of `grasp gripper show`'s page up to its data and script.
extern const char kGripperPageBody[];

/// gripper_page.js: reads the JSON in #gripper-data and draws the gripper in the 3-D, front,
/// side and top views; records data-triangles and data-parts; sets the ready flag.
extern const char kGripperPageScript[];

}  // namespace grasp::report::assets
