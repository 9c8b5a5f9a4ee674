#pragma once
/// @file
/// Loading meshes from files into a cleaned TriangleMesh: the public entry point of the readers
/// (off_reader.h, ply_reader.h, assimp_import.h for the rest) and the cleaning
/// (mesh_cleaning.h).

#include <stdexcept>
#include <string>

#include "common/param_field.h"
#include "geometry/mesh.h"

namespace grasp::geometry {

/// Thrown for a mesh that cannot be used; what() is one line naming the file and the problem.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Cleaning applied while loading.
struct MeshLoadParams {
  /// Vertices closer than this (in file units, relative to the bounding-box diagonal times
  /// 1e-9 when <= 0) are merged; textured OBJ files repeat positions at UV seams.
  double merge_distance = 0.0;
  /// Orient the triangles consistently and outward (OrientOutward): scans are often wound
  /// inward, which would put every normal and the centroid on the wrong side.
  bool orient_outward = true;
  /// Polygons with more corners are refused (assimp's triangulation of a huge polygon takes
  /// time quadratic in its corners).
  int max_polygon_vertices = 1000;
  /// COLLADA only: rotate a file whose <up_axis> is Z_UP or X_UP so that its up axis becomes
  /// +y (assimp's default, true), or keep the file's coordinates (false). The <unit meter>
  /// scale is applied either way (assimp 5.2 always applies it). URDF meshes are read with
  /// false: ROS tools ignore up_axis, and the Robotiq 2F-85's and Franka hand's Z_UP visual
  /// meshes only line up with their collision meshes that way (gripper/KINEMATICS.md).
  bool apply_collada_up_axis = true;

  /// The fields (common/param_field.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("merge_distance",
                       "Vertices closer than this are merged; 0 = 1e-9 of the bounding-box "
                       "diagonal")
                 .In(Range::AtLeast(0.0))
                 .Use(FieldUse::kInternal),
             &merge_distance);
    a->Visit(FieldInfo("orient_outward", "Orient the triangles consistently and outward")
                 .Use(FieldUse::kInternal),
             &orient_outward);
    a->Visit(FieldInfo("max_polygon_vertices", "Polygons with more corners are refused")
                 .In(Range::AtLeast(3))
                 .Use(FieldUse::kInternal),
             &max_polygon_vertices);
    a->Visit(FieldInfo("apply_collada_up_axis",
                       "COLLADA: rotate the file's up axis onto +y (else keep its coordinates)")
                 .Use(FieldUse::kInternal),
             &apply_collada_up_axis);
  }
};

/// What the loader found and what it dropped.
struct MeshLoadReport {
  /// Vertices as assimp reads them, over all sub-meshes and node instances (OBJ and STL give
  /// one per face corner). input_vertices - merged_vertices - unused_vertices is the number of
  /// vertices of the loaded mesh.
  int input_vertices = 0;
  int input_faces = 0;            ///< faces of any kind in the file
  int merged_vertices = 0;        ///< vertices removed by merging duplicates by position
  int dropped_degenerate = 0;     ///< zero-area triangles (after merging) removed
  int dropped_lines_points = 0;   ///< line and point primitives removed
  int unused_vertices = 0;        ///< vertices referenced by no kept triangle, removed
  int flipped_triangles = 0;      ///< windings reversed to orient the mesh (OrientOutward)
  int inverted_components = 0;    ///< closed pieces wound inward, turned inside out
  int conflicting_triangles = 0;  ///< triangles no consistent orientation reaches (non-orientable)
};

/// A loaded mesh and its report.
struct LoadedMesh {
  TriangleMesh mesh;
  MeshLoadReport report;
};

/// Loads OBJ, STL (ascii and binary), PLY and OFF (`.ply` and `.off`: read by our own readers,
/// since assimp 5.2's crash, loop or allocate gigabytes on malformed files) and the other
/// formats assimp reads, triangulates
/// polygons, merges duplicate vertices by position, drops zero-area faces, lines and points,
/// removes unused vertices and orients the triangles outward. Nothing is printed.
/// @throws MeshError if the file is missing, not a regular file or unreadable, assimp fails, an
///         OFF or PLY header declares more elements than the file can hold, a polygon has more
///         than max_polygon_vertices corners, no triangle is left, or a coordinate of a triangle
///         is not finite or beyond kMaxMeshCoordinate. Does not check closedness or volume: see
///         mesh_check.h.
LoadedMesh LoadMesh(const std::string& path, const MeshLoadParams& params = {});

/// Largest magnitude of a mesh coordinate (in the file's units): beyond it areas, volumes and
/// inertias overflow (1e308 read as "zero area").
constexpr double kMaxMeshCoordinate = 1e9;

/// Cleans a mesh given as arrays (V x 3 positions, F x 3 vertex indices) the way LoadMesh
/// cleans a file's: merges duplicate vertices, drops zero-area triangles and unused vertices,
/// orients the triangles outward. `name` names the mesh in errors; the report's input counts
/// are V and F.
/// @throws MeshError "NAME: ..." for a vertex index out of range, no faces, a non-finite
///         coordinate of a triangle's vertex or one beyond kMaxMeshCoordinate, or no triangle
///         of non-zero area.
LoadedMesh CleanMesh(const Points3& vertices, const Triangles& triangles, const std::string& name,
                     const MeshLoadParams& params = {});

}  // namespace grasp::geometry
