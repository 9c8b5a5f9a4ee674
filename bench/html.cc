#include "bench/html.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "io/html.h"

namespace grasp::bench {
namespace {

using io::HtmlEscape;

/// The statistics drawn as grouped bars.
const char* const kBarCharts[] = {"candidates_per_second", "collision_free_rate",
                                  "force_closure_rate",    "first_force_closure_seconds",
                                  "best_min_radius",       "best_volume",
                                  "best_epsilon",          "diversity",
                                  "tau_min_radius_volume", "tau_min_radius_epsilon",
                                  "tau_volume_epsilon"};

const char* const kColors[] = {"#4269d0", "#efb118", "#ff725c", "#6cc5b0",
                               "#3ca951", "#ff8ab7", "#a463f2", "#97bbf5"};

std::string Color(int i) { return kColors[i % 8]; }

std::string Num(double v, int digits = 4) {
  std::ostringstream out;
  if (std::abs(v) >= 1000.0)
    out << std::fixed << std::setprecision(0);
  else
    out << std::setprecision(digits);
  out << v;
  return out.str();
}

/// Exact text for data attributes.
std::string Exact(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

const BenchStatistic& StatisticNamed(const std::string& name, int* index) {
  const std::vector<BenchStatistic>& all = BenchStatistics();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) {
      *index = static_cast<int>(i);
      return all[i];
    }
  }
  *index = 0;
  return all[0];
}

/// The mean of statistic `s` per entry (nullopt for failed entries or undefined values),
/// indexed [config][object].
std::vector<std::vector<std::optional<double>>> Means(const BenchReport& report, int s) {
  std::vector<std::vector<std::optional<double>>> means(
      report.configs.size(), std::vector<std::optional<double>>(report.objects.size()));
  for (const BenchEntry& e : report.entries) {
    if (e.ok) means[e.config][e.object] = SummarizeEntry(e)[s].mean;
  }
  return means;
}

/// A grouped bar chart of one statistic: a group per object, a bar per config.
std::string BarChart(const BenchReport& report, const std::string& name) {
  int s = 0;
  const BenchStatistic& stat = StatisticNamed(name, &s);
  const auto means = Means(report, s);
  const int configs = static_cast<int>(report.configs.size());
  const int objects = static_cast<int>(report.objects.size());
  double lo = 0.0, hi = 0.0;
  for (const auto& row : means) {
    for (const auto& v : row) {
      if (v && std::isfinite(*v)) {
        lo = std::min(lo, *v * stat.table_scale);
        hi = std::max(hi, *v * stat.table_scale);
      }
    }
  }
  if (hi - lo <= 0.0) hi = lo + 1.0;
  constexpr double kBar = 16, kGap = 24, kLeft = 60, kTop = 16, kPlot = 180;
  // the object labels turned by kLabelAngle below their groups, their room from the longest
  constexpr double kLabelAngle = 40.0, kCharWidth = 6.2;
  std::size_t longest = 0;
  for (const auto& object : report.objects) longest = std::max(longest, object.name.size());
  const double kBottom =
      std::max(56.0, 24.0 + kCharWidth * longest * std::sin(kLabelAngle * M_PI / 180.0));
  const double group = configs * kBar + kGap;
  const double width = std::max(360.0, kLeft + objects * group + 10);
  const double height = kTop + kPlot + kBottom;
  auto y_of = [&](double v) { return kTop + kPlot * (hi - v) / (hi - lo); };

  std::ostringstream bars;
  int drawn = 0;
  for (int o = 0; o < objects; ++o) {
    const double x0 = kLeft + o * group + kGap / 2;
    for (int c = 0; c < configs; ++c) {
      const std::optional<double>& v = means[c][o];
      if (!v || !std::isfinite(*v)) continue;
      const double value = *v * stat.table_scale;
      const double y = std::min(y_of(value), y_of(0.0));
      const double h = std::max(std::abs(y_of(value) - y_of(0.0)), 0.5);
      bars << "<rect class=\"bar\" x=\"" << Num(x0 + c * kBar, 6) << "\" y=\"" << Num(y, 6)
           << "\" width=\"" << kBar - 2 << "\" height=\"" << Num(h, 6) << "\" fill=\"" << Color(c)
           << "\" data-config=\"" << HtmlEscape(report.configs[c].name) << "\" data-object=\""
           << HtmlEscape(report.objects[o].name) << "\" data-value=\"" << Exact(*v) << "\"><title>"
           << HtmlEscape(report.configs[c].name) << " / " << HtmlEscape(report.objects[o].name)
           << ": " << Num(value) << "</title></rect>\n";
      ++drawn;
    }
    const double label_x = x0 + configs * kBar / 2, label_y = kTop + kPlot + 12;
    bars << "<text class=\"label\" x=\"" << Num(label_x, 6) << "\" y=\"" << Num(label_y, 6)
         << "\" text-anchor=\"end\" transform=\"rotate(" << -kLabelAngle << " " << Num(label_x, 6)
         << " " << Num(label_y, 6) << ")\">" << HtmlEscape(report.objects[o].name) << "</text>\n";
  }
  std::ostringstream out;
  out << "<figure><figcaption>" << HtmlEscape(stat.header) << " <code>" << HtmlEscape(stat.name)
      << "</code></figcaption>\n<svg class=\"chart\" data-chart=\"bars\" data-statistic=\""
      << HtmlEscape(stat.name) << "\" data-bars=\"" << drawn << "\" data-groups=\"" << objects
      << "\" data-series=\"" << configs << "\" width=\"" << Num(width, 6) << "\" height=\""
      << Num(height, 6) << "\" viewBox=\"0 0 " << Num(width, 6) << " " << Num(height, 6)
      << "\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\">\n";
  // axis: the zero line and the extremes
  for (double tick : {lo, 0.0, hi}) {
    if (tick == 0.0 && (lo == 0.0 || hi == 0.0) && tick != lo) continue;
    out << "<line class=\"grid\" x1=\"" << kLeft << "\" x2=\"" << Num(width - 10, 6) << "\" y1=\""
        << Num(y_of(tick), 6) << "\" y2=\"" << Num(y_of(tick), 6) << "\"/>"
        << "<text class=\"tick\" x=\"" << kLeft - 4 << "\" y=\"" << Num(y_of(tick) + 4, 6)
        << "\" text-anchor=\"end\">" << Num(tick, 3) << "</text>\n";
  }
  out << bars.str() << "</svg></figure>\n";
  return out.str();
}

/// Best min_radius against candidates per second, a point per config and object.
std::string Scatter(const BenchReport& report) {
  int sx = 0, sy = 0;
  StatisticNamed("candidates_per_second", &sx);
  StatisticNamed("best_min_radius", &sy);
  const auto xs = Means(report, sx), ys = Means(report, sy);
  struct Point {
    int config, object;
    double x, y;
  };
  std::vector<Point> points;
  double x_hi = 0.0, y_hi = 0.0;
  for (std::size_t c = 0; c < xs.size(); ++c) {
    for (std::size_t o = 0; o < xs[c].size(); ++o) {
      const auto& x = xs[c][o];
      const auto& y = ys[c][o];
      if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) continue;
      points.push_back({static_cast<int>(c), static_cast<int>(o), *x, *y});
      x_hi = std::max(x_hi, *x);
      y_hi = std::max(y_hi, *y);
    }
  }
  if (x_hi <= 0.0) x_hi = 1.0;
  if (y_hi <= 0.0) y_hi = 1.0;
  constexpr double kLeft = 60, kTop = 16, kW = 420, kH = 240;
  auto px = [&](double x) { return kLeft + kW * x / x_hi; };
  auto py = [&](double y) { return kTop + kH * (1.0 - y / y_hi); };
  std::ostringstream out;
  out << "<figure><figcaption>best min_radius vs. candidates/s (one point per config and "
         "object)</figcaption>\n<svg class=\"chart\" data-chart=\"scatter\" "
         "data-statistic=\"best_min_radius:candidates_per_second\" data-points=\""
      << points.size() << "\" width=\"" << kLeft + kW + 20 << "\" height=\"" << kTop + kH + 40
      << "\" viewBox=\"0 0 " << kLeft + kW + 20 << " " << kTop + kH + 40
      << "\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\">\n"
      << "<line class=\"axis\" x1=\"" << kLeft << "\" y1=\"" << kTop + kH << "\" x2=\""
      << kLeft + kW << "\" y2=\"" << kTop + kH << "\"/><line class=\"axis\" x1=\"" << kLeft
      << "\" y1=\"" << kTop << "\" x2=\"" << kLeft << "\" y2=\"" << kTop + kH << "\"/>\n"
      << "<text class=\"tick\" x=\"" << kLeft - 4 << "\" y=\"" << kTop + 4
      << "\" text-anchor=\"end\">" << Num(y_hi, 3) << "</text><text class=\"tick\" x=\""
      << kLeft - 4 << "\" y=\"" << kTop + kH + 4 << "\" text-anchor=\"end\">0</text>\n"
      << "<text class=\"tick\" x=\"" << kLeft + kW << "\" y=\"" << kTop + kH + 16
      << "\" text-anchor=\"end\">" << Num(x_hi, 3) << " candidates/s</text>\n";
  for (const Point& p : points) {
    out << "<circle class=\"point\" cx=\"" << Num(px(p.x), 6) << "\" cy=\"" << Num(py(p.y), 6)
        << "\" r=\"5\" fill=\"" << Color(p.config) << "\" data-config=\""
        << HtmlEscape(report.configs[p.config].name) << "\" data-object=\""
        << HtmlEscape(report.objects[p.object].name) << "\" data-x=\"" << Exact(p.x)
        << "\" data-y=\"" << Exact(p.y) << "\"><title>" << HtmlEscape(report.configs[p.config].name)
        << " / " << HtmlEscape(report.objects[p.object].name) << ": " << Num(p.x) << " cand/s, "
        << Num(p.y) << "</title></circle>\n";
  }
  out << "</svg></figure>\n";
  return out.str();
}

/// Counts, per chart, the labels whose drawn (turned) boxes overlap another's: data-overlaps.
constexpr const char* kLabelScript =
    "function quad(t) {\n"
    "  var b = t.getBBox(), m = t.getCTM();\n"
    "  return [[b.x, b.y], [b.x + b.width, b.y], [b.x + b.width, b.y + b.height],\n"
    "          [b.x, b.y + b.height]].map(function (p) {\n"
    "    return [m.a * p[0] + m.c * p[1] + m.e, m.b * p[0] + m.d * p[1] + m.f]; });\n"
    "}\n"
    "function apart(p, q) {\n"
    "  return [p, q].some(function (r) { return r.some(function (a, i) {\n"
    "    var b = r[(i + 1) % r.length], nx = a[1] - b[1], ny = b[0] - a[0];\n"
    "    var dot = function (c) { return nx * c[0] + ny * c[1]; };\n"
    "    var lo1 = Math.min.apply(null, p.map(dot)), hi1 = Math.max.apply(null, p.map(dot));\n"
    "    var lo2 = Math.min.apply(null, q.map(dot)), hi2 = Math.max.apply(null, q.map(dot));\n"
    "    return hi1 <= lo2 || hi2 <= lo1; }); });\n"
    "}\n"
    "document.querySelectorAll('svg.chart').forEach(function (svg) {\n"
    "  var quads = Array.prototype.map.call(svg.querySelectorAll('text.label'), quad), n = 0;\n"
    "  for (var i = 0; i < quads.length; i++)\n"
    "    for (var j = i + 1; j < quads.length; j++) if (!apart(quads[i], quads[j])) n++;\n"
    "  svg.dataset.overlaps = String(n);\n"
    "});\n";

}  // namespace

std::string BenchToHtml(const BenchReport& report, const std::string& version) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<title>grasp bench</title>\n<style>\n"
         "body{font-family:sans-serif;margin:1.5em;color:#222}\n"
         "figure{display:inline-block;margin:0 1.5em 1.5em 0;vertical-align:top}\n"
         "figcaption{font-weight:bold;margin-bottom:.3em}\n"
         ".grid,.axis{stroke:#999;stroke-width:1}.tick,.label{font-size:11px;fill:#444}\n"
         ".legend span{display:inline-block;margin-right:1.2em}\n"
         ".legend i{display:inline-block;width:.9em;height:.9em;margin-right:.3em;"
         "vertical-align:middle}\n"
         "pre{font-size:12px;background:#f6f6f6;padding:.6em;overflow-x:auto}\n"
         "</style>\n</head>\n<body>\n<h1>grasp bench</h1>\n";
  const Json& m = report.machine;
  out << "<p>grasp " << HtmlEscape(version) << "; CPU "
      << HtmlEscape(m.contains("cpu_model") && m["cpu_model"].is_string()
                        ? m["cpu_model"].get<std::string>()
                        : "unknown")
      << ", " << (m.contains("cores") ? m["cores"].dump() : "?") << " cores, "
      << (m.contains("threads_used") ? m["threads_used"].dump() : "?") << " threads; "
      << report.repeats << " repeat(s) per config and object (means drawn).</p>\n"
      << "<p><code>" << HtmlEscape(report.command_line) << "</code></p>\n<p class=\"legend\">";
  for (std::size_t c = 0; c < report.configs.size(); ++c) {
    out << "<span data-config=\"" << HtmlEscape(report.configs[c].name)
        << "\"><i style=\"background:" << Color(static_cast<int>(c)) << "\"></i>"
        << HtmlEscape(report.configs[c].name) << " (" << HtmlEscape(report.configs[c].file)
        << ")</span>";
  }
  out << "</p>\n<div id=\"charts\">\n";
  for (const char* name : kBarCharts) out << BarChart(report, name);
  out << Scatter(report) << "</div>\n<h2>Table</h2>\n<pre>" << HtmlEscape(BenchTable(report))
      << "</pre>\n<script>\n"
      << kLabelScript
      << "document.body.dataset.charts = "
         "String(document.querySelectorAll('svg.chart').length);\n"
         "document.body.dataset.ready = \"1\";\n</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace grasp::bench
