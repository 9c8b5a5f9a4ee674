#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/format.h"
#include "io/csv.h"

namespace grasp::bench {
namespace {

/// The statistics shown in the table, by name.
const char* const kTableColumns[] = {"candidates_per_second",
                                     "collision_free_rate",
                                     "force_closure_rate",
                                     "first_force_closure_seconds",
                                     "kept",
                                     "best_min_radius",
                                     "mean_min_radius",
                                     "best_volume",
                                     "mean_volume",
                                     "best_epsilon",
                                     "mean_epsilon",
                                     "diversity",
                                     "tau_min_radius_volume",
                                     "tau_min_radius_epsilon",
                                     "tau_volume_epsilon"};

/// The statistics whose standard deviation the table shows (with repeats): rates and speeds.
bool ShowsSpread(const std::string& name) {
  return name == "candidates_per_second" || name == "collision_free_rate" ||
         name == "force_closure_rate" || name == "first_force_closure_seconds";
}

int IndexOf(const std::string& name) {
  const std::vector<BenchStatistic>& all = BenchStatistics();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

/// A table number: digits after the point chosen by the statistic.
std::string TableNumber(double value, const std::string& name) {
  std::ostringstream out;
  if (name == "candidates_per_second" || name == "kept") {
    out << std::fixed << std::setprecision(0) << value;
  } else if (name.find("rate") != std::string::npos || name == "first_force_closure_seconds") {
    out << std::fixed << std::setprecision(1) << value;
  } else if (name.rfind("tau_", 0) == 0) {
    out << std::fixed << std::setprecision(2) << value;
  } else if (name == "diversity") {
    out << std::fixed << std::setprecision(3) << value;
  } else {
    out << std::setprecision(4) << value;
  }
  return out.str();
}

std::string Cell(const Summary& s, const BenchStatistic& stat, bool spread) {
  if (!s.mean) return "-";
  std::string text = TableNumber(*s.mean * stat.table_scale, stat.name);
  if (spread && ShowsSpread(stat.name)) {
    text += " ±" + (s.std ? TableNumber(*s.std * stat.table_scale, stat.name) : "-");
  }
  return text;
}

/// Shortest exact text of a number; "" when undefined or not finite (an empty CSV field).
std::string CsvNumber(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return "";
  return FormatNumber(*value);
}

Json OptionalNumber(const std::optional<double>& value) {
  return value ? io::Number(*value) : Json(nullptr);
}

Json SummaryToJson(const Summary& s) {
  Json out;
  out["mean"] = OptionalNumber(s.mean);
  out["std"] = OptionalNumber(s.std);
  out["n"] = s.n;
  return out;
}

Json StatsToJson(const std::vector<Summary>& summaries) {
  Json out = Json::object();
  const std::vector<BenchStatistic>& all = BenchStatistics();
  for (std::size_t i = 0; i < all.size(); ++i) out[all[i].name] = SummaryToJson(summaries[i]);
  return out;
}

Json RunToJson(const RunStats& r) {
  Json out;
  out["seed"] = r.seed;
  out["candidates"] = r.candidates;
  out["collision_free"] = r.collision_free;
  out["force_closure"] = r.force_closure;
  out["scored"] = r.scored;
  out["search_seconds"] = r.search_seconds;
  for (const BenchStatistic& stat : BenchStatistics()) out[stat.name] = OptionalNumber(stat.get(r));
  out["kept"] = r.kept;
  Json scores = Json::array();
  for (double s : r.scores) scores.push_back(io::Number(s));
  out["scores"] = scores;
  return out;
}

/// Mean of a counter over the runs; nullopt without runs.
std::optional<double> MeanCount(const BenchEntry& entry, long RunStats::*field) {
  if (entry.runs.empty()) return std::nullopt;
  double sum = 0.0;
  for (const RunStats& r : entry.runs) sum += static_cast<double>(r.*field);
  return sum / static_cast<double>(entry.runs.size());
}

}  // namespace

std::vector<Summary> SummarizeEntry(const BenchEntry& entry) {
  std::vector<Summary> out;
  for (const BenchStatistic& stat : BenchStatistics()) {
    std::vector<std::optional<double>> values;
    for (const RunStats& r : entry.runs) values.push_back(stat.get(r));
    out.push_back(Summarize(values));
  }
  return out;
}

bool Evaluated(const BenchEntry& entry) {
  return std::any_of(entry.runs.begin(), entry.runs.end(),
                     [](const RunStats& r) { return r.collision_free > 0; });
}

bool IsSpeed(const std::string& name) { return name.find("per_second") != std::string::npos; }

std::vector<Summary> AggregateConfig(const BenchReport& report, int config) {
  const std::vector<BenchStatistic>& all = BenchStatistics();
  const std::size_t count = all.size();
  std::vector<std::vector<std::optional<double>>> means(count);
  for (const BenchEntry& entry : report.entries) {
    if (entry.config != config || !entry.ok) continue;
    const std::vector<Summary> s = SummarizeEntry(entry);
    // a speed where nothing reached the evaluator measures the sampler's misses only
    for (std::size_t i = 0; i < count; ++i) {
      if (IsSpeed(all[i].name) && !Evaluated(entry)) continue;
      means[i].push_back(s[i].mean);
    }
  }
  std::vector<Summary> out;
  for (const auto& values : means) out.push_back(Summarize(values));
  return out;
}

std::string BenchTable(const BenchReport& report) {
  const std::vector<BenchStatistic>& all = BenchStatistics();
  const bool spread = report.repeats > 1;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"config", "object", "runs"};
  for (const char* name : kTableColumns) header.push_back(all[IndexOf(name)].header);
  rows.push_back(header);
  auto add_row = [&](const std::string& config, const std::string& object, const std::string& runs,
                     const std::vector<Summary>& s) {
    std::vector<std::string> row = {config, object, runs};
    for (const char* name : kTableColumns) {
      const int i = IndexOf(name);
      row.push_back(Cell(s[i], all[i], spread));
    }
    rows.push_back(row);
  };
  std::vector<std::string> failures;
  for (std::size_t c = 0; c < report.configs.size(); ++c) {
    int ok = 0;
    for (const BenchEntry& e : report.entries) {
      if (e.config != static_cast<int>(c)) continue;
      const std::string& config = report.configs[c].name;
      const std::string& object = report.objects[e.object].name;
      if (!e.ok) {
        std::vector<std::string> row = {config, object, "failed"};
        row.resize(header.size(), "-");
        rows.push_back(row);
        failures.push_back(config + " / " + object + ": " + e.error);
        continue;
      }
      ++ok;
      add_row(config, object, std::to_string(e.runs.size()), SummarizeEntry(e));
    }
    add_row(report.configs[c].name, "(all objects)", std::to_string(ok) + " obj",
            AggregateConfig(report, static_cast<int>(c)));
  }

  // aligned columns: text left, numbers right ("±" is 2 bytes and 1 column)
  auto width = [](const std::string& s) {
    int w = 0;
    for (unsigned char c : s) w += (c & 0xC0) != 0x80;
    return w;
  };
  std::vector<int> widths(header.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], width(row[i]));
  }
  std::ostringstream out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t i = 0; i < rows[r].size(); ++i) {
      const std::string pad(widths[i] - width(rows[r][i]), ' ');
      out << (i ? "  " : "") << (i < 2 ? rows[r][i] + pad : pad + rows[r][i]);
    }
    out << "\n";
  }
  for (const std::string& f : failures) out << "failed: " << f << "\n";
  for (std::size_t c = 0; c < report.configs.size(); ++c) {
    int unevaluated = 0;
    for (const BenchEntry& e : report.entries) {
      unevaluated += e.config == static_cast<int>(c) && e.ok && !Evaluated(e);
    }
    if (unevaluated > 0) {
      out << "note: " << report.configs[c].name << ": the (all objects) speeds leave out "
          << unevaluated << " object" << (unevaluated == 1 ? "" : "s")
          << " where no candidate reached the evaluator\n";
    }
  }
  return out.str();
}

std::string BenchCsvHeader() {
  std::string header =
      "config,object,kind,status,error,runs,candidates,collision_free,force_closure";
  for (const BenchStatistic& stat : BenchStatistics()) {
    header += "," + stat.name + "_mean," + stat.name + "_std";
  }
  return header;
}

std::string BenchToCsv(const BenchReport& report) {
  std::ostringstream out;
  out << BenchCsvHeader() << "\n";
  auto add_stats = [&](const std::vector<Summary>& s) {
    for (const Summary& summary : s)
      out << "," << CsvNumber(summary.mean) << "," << CsvNumber(summary.std);
  };
  for (std::size_t c = 0; c < report.configs.size(); ++c) {
    const std::string config = io::CsvField(report.configs[c].name);
    int ok = 0;
    for (const BenchEntry& e : report.entries) {
      if (e.config != static_cast<int>(c)) continue;
      out << config << "," << io::CsvField(report.objects[e.object].name) << ",object,"
          << (e.ok ? "ok" : "failed") << "," << io::CsvField(e.error) << "," << e.runs.size() << ","
          << CsvNumber(MeanCount(e, &RunStats::candidates)) << ","
          << CsvNumber(MeanCount(e, &RunStats::collision_free)) << ","
          << CsvNumber(MeanCount(e, &RunStats::force_closure));
      if (e.ok) {
        ++ok;
        add_stats(SummarizeEntry(e));
      } else {
        add_stats(std::vector<Summary>(BenchStatistics().size()));
      }
      out << "\n";
    }
    out << config << ",,aggregate,ok,," << ok << ",,,";
    add_stats(AggregateConfig(report, static_cast<int>(c)));
    out << "\n";
  }
  return out.str();
}

Json BenchToJson(const BenchReport& report, const std::string& version) {
  Json doc;
  doc["grasp_version"] = version;
  doc["command_line"] = report.command_line;
  doc["machine"] = report.machine;
  doc["repeats"] = report.repeats;
  doc["objects_source"] = report.objects_source;
  Json configs = Json::array();
  for (const BenchConfigInfo& c : report.configs) {
    Json j;
    j["name"] = c.name;
    j["file"] = c.file;
    j["threads_used"] = c.threads_used;
    j["params"] = c.params;
    configs.push_back(j);
  }
  doc["configs"] = configs;
  Json objects = Json::array();
  for (const MeshEntry& o : report.objects) objects.push_back({{"name", o.name}, {"mesh", o.path}});
  doc["objects"] = objects;
  Json results = Json::array();
  for (const BenchEntry& e : report.entries) {
    Json j;
    j["config"] = report.configs[e.config].name;
    j["object"] = report.objects[e.object].name;
    j["mesh"] = report.objects[e.object].path;
    j["status"] = e.ok ? "ok" : "failed";
    j["error"] = e.ok ? Json(nullptr) : Json(e.error);
    Json runs = Json::array();
    for (const RunStats& r : e.runs) runs.push_back(RunToJson(r));
    j["runs"] = runs;
    j["stats"] = e.ok ? StatsToJson(SummarizeEntry(e)) : Json(nullptr);
    results.push_back(j);
  }
  doc["results"] = results;
  Json aggregates = Json::array();
  for (std::size_t c = 0; c < report.configs.size(); ++c) {
    Json j;
    j["config"] = report.configs[c].name;
    int ok = 0, failed = 0;
    for (const BenchEntry& e : report.entries) {
      if (e.config == static_cast<int>(c)) (e.ok ? ok : failed)++;
    }
    j["objects"] = ok;
    j["failed"] = failed;
    j["stats"] = StatsToJson(AggregateConfig(report, static_cast<int>(c)));
    aggregates.push_back(j);
  }
  doc["aggregates"] = aggregates;
  return doc;
}

}  // namespace grasp::bench
