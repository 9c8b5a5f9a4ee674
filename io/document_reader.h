#pragma once
/// @file
/// Typed reading of JSON and YAML documents, with messages naming the document, the field's
/// path (e.g. grasps[1].contacts[0].normal[2]) and, for YAML, its line.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/json.h"

namespace grasp::io {

/// Where the values of a document parsed from YAML came from (io/yaml.h), by path.
struct SourceMap {
  std::map<std::string, int> lines;            ///< 1-based line of each value
  std::map<std::string, std::string> scalars;  ///< each scalar as written
};

/// A value of a document being read. Every read checks the type and throws
/// InputError "DOCUMENT: PATH (line N): PROBLEM" (PATH omitted at the top, the line when not
/// known), e.g. "contacts file 'c.json': contacts[0].normal: must be a list of 3 numbers, got
/// string \"up\"". The node refers into `root`, which must outlive it.
class DocumentNode {
 public:
  /// The top of a document; `document` names it ("contacts file 'c.json'").
  DocumentNode(const Json& root, std::string document, const SourceMap* source = nullptr);

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  /// "DOCUMENT: PATH (line N)", the prefix of every message about this value.
  std::string Where() const;
  /// @throws InputError "Where(): PROBLEM".
  [[noreturn]] void Fail(const std::string& problem) const;
  /// The value for messages: "number 3", "string \"x\"", "an array of 2"; from YAML the
  /// scalar as written ('abc'), "a list" or "a map".
  std::string Describe() const;

  bool IsNull() const { return value_->is_null(); }
  bool IsObject() const { return value_->is_object(); }
  bool IsArray() const { return value_->is_array(); }
  bool IsString() const { return value_->is_string(); }

  /// True when this is an object with `key`.
  bool Has(const std::string& key) const;
  /// The member `key`. @throws InputError unless this is an object that has it.
  DocumentNode Get(const std::string& key) const;
  /// The member `key`, or nullopt when absent (or when this is not an object).
  std::optional<DocumentNode> Find(const std::string& key) const;
  /// The keys of this object, in document order. @throws InputError for a non-object.
  std::vector<std::string> Keys() const;
  /// Checks that this is an object whose keys are all in `allowed`.
  /// @throws InputError "... KEY: unknown key (allowed: a, b, c)" for the first other key.
  void CheckKeys(const std::vector<std::string>& allowed) const;

  /// Elements of a list. @throws InputError "must be WHAT, got ..." for a non-list.
  std::size_t Size(const std::string& what = "a list") const;
  /// Element `index` of a list. @pre index < Size().
  DocumentNode At(std::size_t index) const;

  /// A finite number. @throws InputError otherwise.
  double Number() const;
  /// An integer that fits an int.
  int Int() const;
  /// An integer >= 0.
  std::uint64_t Unsigned() const;
  bool Bool() const;
  /// A string (for YAML, any scalar as written: `name: 123` reads "123").
  std::string String() const;
  /// A list of exactly `count` finite numbers.
  std::vector<double> Numbers(std::size_t count) const;
  /// A list of 3 finite numbers.
  Eigen::Vector3d Vector3() const;

 private:
  DocumentNode(const Json* value, std::string path, const DocumentNode& parent);

  const Json* value_;
  std::string path_;
  std::string document_;
  const SourceMap* source_;
};

}  // namespace grasp::io
