#include "common/param_field.h"

namespace grasp {
namespace {

/// A bound as text: integers without an exponent ("100000000"), others as FormatNumber.
std::string Bound(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  return FormatNumber(value);
}

}  // namespace

bool Range::Accepts(double value) const {
  if (std::isnan(value)) return false;
  if (std::isinf(value)) return infinity && value > 0.0;
  if (min_open ? !(value > min) : !(value >= min)) return false;
  return value <= max;
}

std::string Range::Describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  std::string text;
  if (has_min && has_max) {
    text = "between " + Bound(min) + " and " + Bound(max);
  } else if (has_min) {
    text = (min_open ? "> " : ">= ") + Bound(min);
  } else if (has_max) {
    text = "<= " + Bound(max);
  }
  if (infinity) text += text.empty() ? "a number or inf" : " or inf";
  return text;
}

std::string Range::Check(double value, bool integer) const {
  if (Accepts(value)) return "";
  const std::string bounds = Describe();
  if (integer) return "must be " + bounds;
  if (infinity) {
    return std::string("must be ") + (std::isfinite(min) || std::isfinite(max) ? "a number " : "") +
           bounds;
  }
  return "must be a finite number" + (bounds.empty() ? std::string() : " " + bounds);
}

}  // namespace grasp
