#pragma once
/// @file
/// Parameter fields: each params struct lists its fields once, with key, help, unit and range,
/// in a `Serialize(Archive*)` member (after Drake's `Serialize`). Archives walk that list to
/// build the command-line options and `--help`, read and write the YAML config and the JSON
/// `params` block, and validate. Adding a parameter is one line in its struct's Serialize.
///
/// An archive is any class with
/// @code
/// template <typename T> void Visit(const FieldInfo& info, T* value);  // a field
/// template <typename T> void Derived(const char* key, const T& value);  // an output-only value
/// @endcode
/// Fields are visited in the order of the JSON `params` block.

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "common/format.h"

namespace grasp {

/// The numbers a numeric parameter accepts: an interval with open or closed ends, plus
/// +infinity when `infinity` is set (written "inf").
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool infinity = false;

  /// Every finite number.
  static Range Any() { return {}; }
  /// [min, inf).
  static Range AtLeast(double min) { return {min, std::numeric_limits<double>::infinity()}; }
  /// (min, inf).
  static Range Above(double min) {
    Range r = AtLeast(min);
    r.min_open = true;
    return r;
  }
  /// [min, max].
  static Range Between(double min, double max) { return {min, max}; }
  /// The same range with +infinity also accepted.
  Range OrInfinity() const {
    Range r = *this;
    r.infinity = true;
    return r;
  }

  /// True when `value` is accepted.
  bool Accepts(double value) const;
  /// What accepted values are, for messages and help: "between 1 and 360", ">= 0", "> 0",
  /// ">= 0 or inf"; "" for Any().
  std::string Describe() const;
  /// "" when `value` is accepted, else the problem: for integers e.g. "must be between 1 and
  /// 360", for real numbers "must be a finite number >= 0" (or "must be a number >= 0 or inf").
  std::string Check(double value, bool integer = false) const;
};

/// How a field is used.
enum class FieldUse {
  kOption,    ///< a command-line option, a config key and a `params` entry (read and written)
  kOutput,    ///< written to `params` (derived by the library), never read
  kInternal,  ///< validated only: not an option, not written
};

/// What is known of a field besides its value.
struct FieldInfo {
  const char* key = "";          ///< YAML and JSON key; on the command line `--key` with '-'
  const char* help = "";         ///< its meaning, without default or range (help adds them)
  const char* unit = "";         ///< "m", "N", "rad", "deg" or "" (dimensionless or counted)
  const char* placeholder = "";  ///< --help placeholder (e.g. "N", "M|inf"); "" picks one
  Range range;                   ///< numeric fields: the accepted values
  FieldUse use = FieldUse::kOption;

  FieldInfo(const char* key_, const char* help_) : key(key_), help(help_) {}
  FieldInfo& In(const Range& r) {
    range = r;
    return *this;
  }
  FieldInfo& Unit(const char* u) {
    unit = u;
    return *this;
  }
  FieldInfo& Placeholder(const char* p) {
    placeholder = p;
    return *this;
  }
  FieldInfo& Use(FieldUse u) {
    use = u;
    return *this;
  }
};

namespace internal {

/// The archive that checks numeric fields against their ranges and vectors for finiteness.
class FieldValidator {
 public:
  template <typename T>
  void Visit(const FieldInfo& info, T* value) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const std::string problem =
          info.range.Check(static_cast<double>(*value), std::is_integral_v<T>);
      if (!problem.empty()) Fail(info, Text(*value), problem);
    } else if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
      if (!value->allFinite()) Fail(info, "", "must hold finite numbers");
    }
  }
  template <typename T>
  void Derived(const char*, const T&) {}

 private:
  template <typename T>
  static std::string Text(T value) {
    if constexpr (std::is_floating_point_v<T>) {
      return FormatNumber(value);
    } else {
      return std::to_string(value);
    }
  }
  [[noreturn]] static void Fail(const FieldInfo& info, const std::string& value,
                                const std::string& problem) {
    throw std::invalid_argument(std::string(info.key) + (value.empty() ? "" : " " + value) + ": " +
                                problem);
  }
};

}  // namespace internal

/// Checks every field of `params` (a struct with `Serialize`) against its range: numbers in
/// range, vectors finite. Other field types are left to the library's own validation.
/// @throws std::invalid_argument "KEY VALUE: must be ..." for the first field out of range.
template <typename Params>
void ValidateFields(const Params& params) {
  Params copy = params;
  internal::FieldValidator validator;
  copy.Serialize(&validator);
}

}  // namespace grasp
