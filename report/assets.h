#pragma once
/// @file
/// The report pages' assets, embedded at build time from report/assets/ (embed_assets.cmake).

#include <string>

namespace grasp::report::assets {

/// three.min.js and examples/js/controls/OrbitControls.js of Debian's libjs-three (the
/// non-module builds: they define the globals THREE and THREE.OrbitControls).
extern const char kThreeScript[];
extern const char kOrbitControlsScript[];
/// three.js's revision ("111"), read from three.min.js at configure time.
extern const char kThreeRevision[];

/// report.css: the style sheet of every page.
extern const char kReportCss[];

/// object_page.html: the body of an object page up to its data and script: headings,
/// canvases, SVG holders, the grasp selector and the table.
extern const char kObjectPageBody[];

/// scene3d.js: the 3-D views shared by the pages (Scene3d: three.js WebGL views of meshes,
/// spheres, arrows and lines; orbit, zoom and pan; picking; what a view drew as data-*).
extern const char kScene3dScript[];

/// svg_labels.js: SvgLabels.textOverlaps, the pairs of overlapping labels of an SVG.
extern const char kSvgLabelsScript[];

/// The <script> elements the 3-D pages share: three.js and OrbitControls (after a comment
/// naming three.js, its version and its MIT licence), svg_labels.js and scene3d.js.
std::string Scene3dScripts();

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
