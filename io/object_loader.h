#pragma once
/// @file
/// Loading the grasped object, as every command does: the mesh file, the evaluator's model,
/// the warnings a user should see, and the `mesh` block of the outputs.

#include <string>
#include <vector>

#include "evaluator/object_model.h"
#include "geometry/mesh_io.h"
#include "io/json.h"

namespace grasp::io {

/// How an object is loaded.
struct ObjectLoadParams {
  /// Lengths are meters (planning with a gripper): warn when the mesh reaches farther than
  /// 2 m from its centroid (millimetres?).
  bool meters = false;
};

/// An object ready to evaluate or plan.
struct LoadedObject {
  std::string path;                 ///< the mesh file as given
  evaluator::ObjectModel model;     ///< in O, the mesh file's frame
  geometry::MeshLoadReport report;  ///< what the loader merged and dropped
  /// One line each: an open or non-manifold mesh; a mesh too large for meters.
  std::vector<std::string> warnings;
};

/// Loads the mesh, builds its model and collects the warnings.
/// @throws InputError if the file does not exist or is a directory; geometry::MeshError if the
///         mesh cannot be read or evaluated (both name the file).
LoadedObject LoadObject(const std::string& path, const ObjectLoadParams& params = {});

/// The `mesh` block: file, sizes, topology, what the loader merged and dropped, mass properties.
Json MeshToJson(const LoadedObject& object);

}  // namespace grasp::io
