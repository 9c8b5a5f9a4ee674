#pragma once
/// @file
/// YAML documents (configs, gripper files) read as JSON values with their lines, so that one
/// typed reader (io/document_reader.h) serves both formats.

#include <cstddef>
#include <string>

#include "io/document_reader.h"
#include "io/json.h"

namespace grasp::io {

/// Most nodes a YAML document may expand to, aliases counted at each use (a 330-byte document
/// of nested anchors expands to hundreds of millions).
constexpr std::size_t kMaxYamlNodes = 100000;
/// Deepest nesting of maps and sequences in a YAML document.
constexpr int kMaxYamlDepth = 64;
/// Largest YAML text, in bytes (16 MiB).
constexpr std::size_t kMaxYamlBytes = 16u << 20;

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
///         "DOCUMENT: PATH (line N): key repeated" or "... a key must be a plain name", and for a
///         text over kMaxYamlBytes, more than kMaxYamlNodes nodes (aliases expanded) or
///         nesting deeper than kMaxYamlDepth.
YamlDocument ParseYaml(const std::string& text, const std::string& document);

}  // namespace grasp::io
