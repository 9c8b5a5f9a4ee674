#pragma once
/// @file
/// The scalar scores of a grasp's full evaluation: one record for the plan CSV, the database's
/// `grasps` table and the report's grasp table (io/scores.h fills it from an EvalResult).

#include <string>

namespace grasp::database {

/// A grasp's scores (radii in units of the total grip normal force).
struct GraspScores {
  std::string status;  ///< evaluator status text ("ok", "wrench_set_flat", ...)
  bool force_closure = false;
  double min_radius_exact = 0.0;  ///< exact minimum of S
  double min_radius = 0.0;        ///< minimum of S on the direction set
  double volume = 0.0;            ///< enclosed by S
  double epsilon = 0.0;           ///< Ferrari-Canny epsilon
  double gws_volume = 0.0;        ///< 6-D volume of the unit grasp wrench space
  int num_hyperplanes = 0;
  bool closed = false;  ///< S defined in every direction
  bool offset_resistible = false;

  /// The plan CSV carries the first kCsvScores scores, in ForEach order.
  static constexpr int kCsvScores = 7;

  /// Calls f(name, value) for every score in column order (value: std::string, bool, int or
  /// double, mutable for a mutable record).
  template <typename F>
  void ForEach(F&& f) {
    f("status", status);
    f("force_closure", force_closure);
    f("min_radius_exact", min_radius_exact);
    f("min_radius", min_radius);
    f("volume", volume);
    f("epsilon", epsilon);
    f("gws_volume", gws_volume);
    f("num_hyperplanes", num_hyperplanes);
    f("closed", closed);
    f("offset_resistible", offset_resistible);
  }
  template <typename F>
  void ForEach(F&& f) const {
    const_cast<GraspScores*>(this)->ForEach(
        [&f](const char* name, const auto& value) { f(name, value); });
  }
};

}  // namespace grasp::database
