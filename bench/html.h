#pragma once
/// @file
/// The `grasp bench` HTML page: self-contained (inline CSS and SVG, no external assets).

#include <string>

#include "bench/report.h"

namespace grasp::bench {

/// The page: the machine and command, a grouped bar chart per plotted statistic (one group
/// per object, one bar per config, the means over the repeats), a scatter of the best
/// min_radius against candidates per second (one point per config and object) and the
/// table. Each chart is an `<svg class="chart">` with `data-chart` ("bars" or "scatter"),
/// `data-statistic`, and `data-bars` or `data-points` (the marks drawn); each mark carries
/// `data-config`, `data-object` and its values. A script sets `document.body.dataset.ready`
/// to "1" (and `dataset.charts` to the chart count) once the page is parsed.
std::string BenchToHtml(const BenchReport& report, const std::string& version);

}  // namespace grasp::bench
