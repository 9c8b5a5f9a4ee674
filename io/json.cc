#include "io/json.h"

#include <cmath>
#include <vector>

#include "io/input_error.h"

namespace grasp::io {
namespace {

/// Removes nlohmann's "[json.exception.parse_error.101] " prefix.
std::string StripExceptionId(const std::string& what) {
  if (!what.empty() && what[0] == '[') {
    const auto close = what.find("] ");
    if (close != std::string::npos) return what.substr(close + 2);
  }
  return what;
}

/// SAX events that only follow the path of the value being read (e.g. grasps[1].contacts[0]),
/// to name the field of a number that overflows: nlohmann reports it without a place.
class PathTracker : public nlohmann::json_sax<nlohmann::json> {
 public:
  /// The path of the value where parsing stopped ("" at the top level).
  std::string path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        path += "[" + std::to_string(frame.index) + "]";
      } else {
        path += (path.empty() ? "" : ".") + frame.key;
      }
    }
    return path;
  }

  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(number_integer_t) override { return Value(); }
  bool number_unsigned(number_unsigned_t) override { return Value(); }
  bool number_float(number_float_t, const string_t&) override { return Value(); }
  bool string(string_t&) override { return Value(); }
  bool binary(binary_t&) override { return Value(); }
  bool start_object(std::size_t) override {
    frames_.push_back({false, 0, ""});
    return true;
  }
  bool key(string_t& key) override {
    frames_.back().key = key;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return Value();
  }
  bool start_array(std::size_t) override {
    frames_.push_back({true, 0, ""});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return Value();
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::json::exception&) override {
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  ///< array: elements read so far
    std::string key;        ///< object: the current key
  };

  /// A value is complete: in an array, the next one has the next index.
  bool Value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }

  std::vector<Frame> frames_;
};

/// DumpJson at an indentation depth.
void DumpAt(const Json& json, int depth, std::string* out) {
  const std::string indent(2 * (depth + 1), ' ');
  const std::string close_indent(2 * depth, ' ');
  if (json.is_object()) {
    if (json.empty()) {
      *out += "{}";
      return;
    }
    *out += "{\n";
    bool first = true;
    for (const auto& [key, value] : json.items()) {
      if (!first) *out += ",\n";
      first = false;
      *out += indent + Json(key).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
      DumpAt(value, depth + 1, out);
    }
    *out += "\n" + close_indent + "}";
    return;
  }
  if (json.is_array()) {
    bool flat = true;
    for (const Json& item : json) flat = flat && !item.is_structured();
    if (flat) {
      *out += "[";
      for (std::size_t i = 0; i < json.size(); ++i) {
        *out += (i ? ", " : "") + json[i].dump(-1, ' ', false, Json::error_handler_t::replace);
      }
      *out += "]";
      return;
    }
    *out += "[\n";
    for (std::size_t i = 0; i < json.size(); ++i) {
      if (i) *out += ",\n";
      *out += indent;
      DumpAt(json[i], depth + 1, out);
    }
    *out += "\n" + close_indent + "]";
    return;
  }
  *out += json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

Json ParseJson(const std::string& text, const std::string& document) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // a number that overflows (406) is valid syntax: name its field like any non-finite number
    if (e.id == 406) {
      PathTracker tracker;
      nlohmann::json::sax_parse(text, &tracker);
      const std::string field = tracker.path().empty() ? "the document" : tracker.path();
      throw InputError(document + ": " + field + " is not finite (" + StripExceptionId(e.what()) +
                       ")");
    }
    throw InputError(document + ": invalid JSON: " + StripExceptionId(e.what()));
  }
}

std::string DumpJson(const Json& json) {
  std::string out;
  DumpAt(json, 0, &out);
  return out + "\n";
}

Json Number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

Json Vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.push_back(Number(v(i)));
  return array;
}

std::string Describe(const Json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return std::string("boolean ") + (value.get<bool>() ? "true" : "false");
  if (value.is_string()) {
    std::string text = value.get<std::string>();
    if (text.size() > 20) text = text.substr(0, 20) + "...";
    return "string \"" + text + "\"";
  }
  if (value.is_number()) return "number " + value.dump();
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  return "an object";
}

}  // namespace grasp::io
