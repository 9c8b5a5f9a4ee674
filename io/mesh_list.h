#pragma once
/// @file
/// The object meshes of a database or benchmark run: a directory searched recursively by
/// extension, or a list file.

#include <string>
#include <vector>

namespace grasp::io {

/// One mesh to plan.
struct MeshEntry {
  /// path relative to the directory (or list file), without extension; for a listed file
  /// outside the list's directory, its parent directory's name and its stem
  std::string name;
  std::string path;  ///< absolute path of the file
};

/// Whether a mesh file's stem says nothing about the object: "textured" (YCB's
/// textured.obj), "nontextured", "textured_simple", "model", "mesh", "object", "untitled",
/// "google_16k", "poisson", "tsdf".
bool IsGenericMeshName(const std::string& stem);

/// The name of the object in a mesh file: its stem, or its folder's name when the stem is
/// generic (".../011_banana/textured.obj" is "011_banana").
std::string ObjectNameOf(const std::string& path);

/// The meshes of `source`: if it is a directory, every regular file below it whose extension
/// (case-insensitive, without the dot) is in `extensions`, sorted by path; if it is a file with
/// one of those extensions, that mesh, named by ObjectNameOf; otherwise a list file with one mesh
/// path per line (relative to the list file's directory; blank lines and lines starting with
/// '#' are skipped), in the file's order.
/// @throws InputError naming `option` and `source` if it does not exist, a listed file is
///         missing, a name appears twice, or no mesh is found.
std::vector<MeshEntry> ListMeshes(const std::string& source,
                                  const std::vector<std::string>& extensions,
                                  const std::string& option);

/// Parses "obj,stl" into lower-case extensions without dots.
/// @throws InputError naming `option` for an empty list or item.
std::vector<std::string> ParseExtensions(const std::string& text, const std::string& option);

}  // namespace grasp::io
