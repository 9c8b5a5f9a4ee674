#pragma once
/// @file
/// Random tabletop arrangements, ACRONYM-style: a few objects dropped onto the table z = 0 of
/// W and settled in MuJoCo (Settle); `grasp scene generate` writes one scene file per object
/// of each (docs/commands/scene.md).

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "common/param_field.h"
#include "geometry/mesh.h"
#include "validate/settle.h"

namespace grasp::validate {

/// How many arrangements, of how many objects, dropped over how large an area.
struct TabletopParams {
  int count = 10;          ///< arrangements
  std::uint64_t seed = 0;  ///< the same seed gives the same arrangements
  int min_objects = 2;     ///< per arrangement (at most the objects given)
  int max_objects = 4;
  double area = 0.3;       ///< m, side of the square over W's origin the objects fall onto

  /// The fields (common/param_field.h); the options of `grasp scene generate`.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("count", "Arrangements to generate").In(Range::Between(1, 100000))
                 .Placeholder("N"),
             &count);
    a->Visit(FieldInfo("seed", "Random seed; the same seed gives the same scenes")
                 .In(Range::AtLeast(0))
                 .Placeholder("S"),
             &seed);
    a->Visit(FieldInfo("min_objects", "Fewest objects per arrangement")
                 .In(Range::Between(1, 50))
                 .Placeholder("N"),
             &min_objects);
    a->Visit(FieldInfo("max_objects",
                       "Most objects per arrangement (at most as many as --objects lists)")
                 .In(Range::Between(1, 50))
                 .Placeholder("N"),
             &max_objects);
    a->Visit(FieldInfo("area", "Side of the square, centred on the origin of W, over which the "
                               "objects are dropped")
                 .Unit("m")
                 .In(Range::Above(0.0))
                 .Placeholder("M"),
             &area);
  }
};

/// One settled arrangement.
struct TabletopArrangement {
  std::vector<int> objects;             ///< indices into the meshes, each once
  std::vector<Eigen::Isometry3d> X_WO;  ///< their settled poses
  double sim_seconds = 0.0;             ///< simulated until at rest
  int attempts = 1;                     ///< drops tried (a drop that did not come to rest is retried)
};

/// Most drops tried per arrangement before giving up.
constexpr int kMaxDrops = 5;

/// `params.count` arrangements of the meshes (each in its frame O, meters), each of
/// min_objects..max_objects distinct objects (fewer when fewer are given) at random
/// orientations, stacked above random points of the area, dropped and settled. Arrangement k
/// depends only on the seed, k and the meshes. Deterministic.
/// @throws std::invalid_argument for no meshes, min_objects > max_objects, or an arrangement
///         that did not come to rest in kMaxDrops drops (naming it).
std::vector<TabletopArrangement> GenerateTabletops(
    const std::vector<const geometry::TriangleMesh*>& meshes, const TabletopParams& params,
    const SettleParams& settle = {});

}  // namespace grasp::validate
