#include "io/yaml.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <set>

#include "io/input_error.h"

namespace grasp::io {
namespace {

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// A plain scalar as the YAML core schema reads it.
Json PlainScalar(const std::string& text) {
  const std::string lower = Lower(text);
  if (text.empty() || text == "~" || lower == "null") return nullptr;
  if (lower == "true") return true;
  if (lower == "false") return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  // integers: decimal digits with an optional sign
  if (text[0] != '+') {
    std::int64_t integer = 0;
    auto r = std::from_chars(begin, end, integer);
    if (r.ec == std::errc() && r.ptr == end) {
      return integer >= 0 ? Json(static_cast<std::uint64_t>(integer)) : Json(integer);
    }
    std::uint64_t large = 0;
    r = std::from_chars(begin, end, large);
    if (r.ec == std::errc() && r.ptr == end) return large;
  }
  if (lower == ".inf" || lower == "+.inf") return std::numeric_limits<double>::infinity();
  if (lower == "-.inf") return -std::numeric_limits<double>::infinity();
  if (lower == ".nan") return std::numeric_limits<double>::quiet_NaN();
  // numbers, read exactly
  const char* number = *begin == '+' ? begin + 1 : begin;
  double value = 0.0;
  const auto r = std::from_chars(number, end, value);
  if (number != end && r.ptr == end &&
      (r.ec == std::errc() || r.ec == std::errc::result_out_of_range)) {
    if (r.ec == std::errc::result_out_of_range) return std::numeric_limits<double>::infinity();
    return value;
  }
  return text;
}

/// What a conversion has used of the budgets kMaxYamlNodes and kMaxYamlDepth.
struct Budget {
  std::size_t nodes = 0;
  int depth = 0;
};

void Convert(const YAML::Node& node, const std::string& path, const std::string& document,
             Json* out, SourceMap* source, Budget* budget) {
  // bounded work: every node counts, an alias at each use
  if (++budget->nodes > kMaxYamlNodes) {
    throw InputError(document + ": more than " + std::to_string(kMaxYamlNodes) +
                     " YAML nodes (aliases counted at each use), at " +
                     (path.empty() ? std::string("the top") : path));
  }
  if (budget->depth > kMaxYamlDepth) {
    throw InputError(document + ": " + path + ": YAML nested deeper than " +
                     std::to_string(kMaxYamlDepth) + " levels");
  }
  struct Deeper {
    explicit Deeper(Budget* b) : budget(b) { ++budget->depth; }
    ~Deeper() { --budget->depth; }
    Budget* budget;
  } deeper(budget);
  // the top's line says nothing
  if (!path.empty() && !node.Mark().is_null()) source->lines[path] = node.Mark().line + 1;
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      *out = Json::object();
      std::set<std::string> seen;
      for (const auto& entry : node) {
        const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        const std::string child = path.empty() ? key : path + "." + key;
        const std::string where =
            document + ": " + child + " (line " + std::to_string(entry.first.Mark().line + 1) + ")";
        if (!entry.first.IsScalar()) throw InputError(where + ": a key must be a plain name");
        if (!seen.insert(key).second) throw InputError(where + ": key repeated");
        Convert(entry.second, child, document, &(*out)[key], source, budget);
      }
      return;
    }
    case YAML::NodeType::Sequence: {
      *out = Json::array();
      for (std::size_t i = 0; i < node.size(); ++i) {
        out->push_back(nullptr);
        Convert(node[i], path + "[" + std::to_string(i) + "]", document, &out->back(), source,
                budget);
      }
      return;
    }
    case YAML::NodeType::Scalar:
      source->scalars[path] = node.Scalar();
      *out = node.Tag() == "!" ? Json(node.Scalar()) : PlainScalar(node.Scalar());
      return;
    default:
      *out = nullptr;
      return;
  }
}

}  // namespace

YamlDocument ParseYaml(const std::string& text, const std::string& document) {
  if (text.size() > kMaxYamlBytes) {
    throw InputError(document + ": YAML text of " + std::to_string(text.size()) +
                     " bytes, more than " + std::to_string(kMaxYamlBytes >> 20) + " MiB");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::string where = document + ": YAML syntax error";
    if (!e.mark.is_null()) {
      where += " at line " + std::to_string(e.mark.line + 1) + ", column " +
               std::to_string(e.mark.column + 1);
    }
    throw InputError(where + ": " + e.msg);
  }
  YamlDocument out;
  Budget budget;
  Convert(root, "", document, &out.root, &out.source, &budget);
  return out;
}

}  // namespace grasp::io
