#include "io/document_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/assert.h"
#include "io/input_error.h"

namespace grasp::io {

DocumentNode::DocumentNode(const Json& root, std::string document, const SourceMap* source)
    : value_(&root), document_(std::move(document)), source_(source) {}

DocumentNode::DocumentNode(const Json* value, std::string path, const DocumentNode& parent)
    : value_(value), path_(std::move(path)), document_(parent.document_), source_(parent.source_) {}

std::string DocumentNode::Where() const {
  std::string where = document_;
  if (!path_.empty()) where += ": " + path_;
  if (source_ != nullptr) {
    const auto line = source_->lines.find(path_);
    if (line != source_->lines.end()) where += " (line " + std::to_string(line->second) + ")";
  }
  return where;
}

void DocumentNode::Fail(const std::string& problem) const {
  throw InputError(Where() + ": " + problem);
}

namespace {

/// A scalar as quoted in a message: its first line, at most 40 characters (a whole file read as
/// one scalar must not become the message).
std::string Abbreviate(const std::string& text) {
  constexpr std::size_t kMaxQuoted = 40;
  const std::size_t end = std::min(text.find('\n'), kMaxQuoted);
  return end < text.size() ? text.substr(0, end) + "..." : text;
}

}  // namespace

std::string DocumentNode::Describe() const {
  // YAML values as YAML names them: the scalar as written, a list, a map
  if (source_ != nullptr) {
    if (value_->is_array()) return "a list";
    if (value_->is_object()) return "a map";
    const auto text = source_->scalars.find(path_);
    if (text != source_->scalars.end()) return "'" + Abbreviate(text->second) + "'";
  }
  return io::Describe(*value_);
}

bool DocumentNode::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

DocumentNode DocumentNode::Get(const std::string& key) const {
  if (!value_->is_object()) Fail("must be a map with '" + key + "', got " + Describe());
  const auto it = value_->find(key);
  if (it == value_->end()) {
    // a missing member is named by its own path and the line of the map that lacks it
    DocumentNode missing(value_, path_.empty() ? key : path_ + "." + key, *this);
    std::string where = document_ + ": " + missing.path_;
    if (source_ != nullptr) {
      const auto line = source_->lines.find(path_);
      if (line != source_->lines.end()) where += " (line " + std::to_string(line->second) + ")";
    }
    throw InputError(where + ": is missing");
  }
  return DocumentNode(&*it, path_.empty() ? key : path_ + "." + key, *this);
}

std::optional<DocumentNode> DocumentNode::Find(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return Get(key);
}

std::vector<std::string> DocumentNode::Keys() const {
  if (!value_->is_object()) Fail("must be a map, got " + Describe());
  std::vector<std::string> keys;
  for (auto it = value_->begin(); it != value_->end(); ++it) keys.push_back(it.key());
  return keys;
}

void DocumentNode::CheckKeys(const std::vector<std::string>& allowed) const {
  for (const std::string& key : Keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
    Get(key).Fail("unknown key (allowed: " + list + ")");
  }
}

std::size_t DocumentNode::Size(const std::string& what) const {
  if (!value_->is_array()) Fail("must be " + what + ", got " + Describe());
  return value_->size();
}

DocumentNode DocumentNode::At(std::size_t index) const {
  GRASP_ASSERT(value_->is_array() && index < value_->size());
  return DocumentNode(&(*value_)[index], path_ + "[" + std::to_string(index) + "]", *this);
}

double DocumentNode::Number() const {
  if (!value_->is_number()) Fail("must be a number, got " + Describe());
  const double value = value_->get<double>();
  if (!std::isfinite(value)) Fail("must be a finite number, got " + Describe());
  return value;
}

int DocumentNode::Int() const {
  if (!value_->is_number_integer()) Fail("must be an integer, got " + Describe());
  const auto value = value_->get<std::int64_t>();
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() > std::numeric_limits<int>::max()) {
    Fail("is too large, got " + Describe());
  }
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    Fail("is too large, got " + Describe());
  }
  return static_cast<int>(value);
}

std::uint64_t DocumentNode::Unsigned() const {
  if (!value_->is_number_unsigned()) Fail("must be an integer >= 0, got " + Describe());
  return value_->get<std::uint64_t>();
}

bool DocumentNode::Bool() const {
  if (!value_->is_boolean()) Fail("must be true or false, got " + Describe());
  return value_->get<bool>();
}

std::string DocumentNode::String() const {
  if (value_->is_string()) return value_->get<std::string>();
  if (source_ != nullptr && value_->is_primitive() && !value_->is_null()) {
    const auto text = source_->scalars.find(path_);
    if (text != source_->scalars.end()) return text->second;
  }
  Fail("must be a string, got " + Describe());
}

std::vector<double> DocumentNode::Numbers(std::size_t count) const {
  const std::string what = "a list of " + std::to_string(count) + " numbers";
  if (!value_->is_array() || value_->size() != count) {
    Fail("must be " + what + ", got " +
         (value_->is_array() ? "a list of " + std::to_string(value_->size()) : Describe()));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) values.push_back(At(i).Number());
  return values;
}

Eigen::Vector3d DocumentNode::Vector3() const {
  const std::vector<double> v = Numbers(3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace grasp::io
