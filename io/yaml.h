#pragma once
/// @file
/// YAML documents (configs, gripper files) read as JSON values with their lines, so that one
/// typed reader (io/document_reader.h) serves both formats.

#include <string>

#include "io/document_reader.h"
#include "io/json.h"

namespace grasp::io {

/// A YAML document as JSON, with where each value came from.
struct YamlDocument {
  Json root;         ///< maps as objects (key order kept), sequences as arrays, scalars typed
  SourceMap source;  ///< line and text of every value, by path
  /// The top, for reading (refers into this document).
  DocumentNode Top(const std::string& document) const { return {root, document, &source}; }
};

/// Parses YAML text. Plain scalars become null (`~`, `null`, empty), booleans (`true`,
/// `false`), integers, numbers (decimal, `.inf`, `-.inf`, `.nan`) or strings; quoted scalars
/// are strings. `document` names it in messages.
/// @throws InputError "DOCUMENT: YAML syntax error at line L, column C: ..." for bad syntax,
///         and "DOCUMENT: PATH (line N): key repeated" or "... a key must be a plain name".
YamlDocument ParseYaml(const std::string& text, const std::string& document);

}  // namespace grasp::io
