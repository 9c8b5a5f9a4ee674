#pragma once
/// @file
/// The disturbance-force surface S(u) by three algorithms that agree on every input:
/// `naive` (the O(D V H) reference), `paper` (Algorithm 1: sorted hyperplane buckets, sorted
/// vertices, early break) and `fast` (the support-function form of math note 3: with every
/// vertex eligible a walk on the points' hull per hyperplane (3.2); with cones a walk per
/// eligible point on the hyperplanes' dual graph, the polar polytope's edges, in place of the
/// per-point 3-D hulls of 3.4).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "evaluator/disturbance.h"
#include "evaluator/wrench_hull.h"
#include "geometry/types.h"

namespace grasp::evaluator {

/// The shifted UGWS P' = P + w_o in unscaled coordinates about R: a grasp holds the wrench
/// w (about R) iff a_f.row(k) . f + a_tau.row(k) . tau <= beta(k) for all k, with beta > 0
/// when the offset is resistible. Also stores the support-function form of math note 3:
/// g_k(p) = c.row(k) + p x t.row(k), c = -a_f / beta, t = a_tau / beta.
struct Hyperplanes {
  Points3 a_f;                              ///< H x 3 force parts
  Points3 a_tau;                            ///< H x 3 torque parts (unscaled)
  Eigen::VectorXd beta;                     ///< H shifted offsets beta'_k
  Points3 c;                                ///< H x 3: -a_f / beta
  Points3 t;                                ///< H x 3: a_tau / beta
  std::vector<std::vector<int>> neighbors;  ///< dual graph of the hyperplanes (from the hull)
  int size() const { return static_cast<int>(beta.size()); }
};

/// Shifts the hull by the offset wrench w_RO = [force; torque about R] (unscaled) and
/// converts it to unscaled coordinates. Hyperplane k is resistible iff beta'(k) > 0.
Hyperplanes ShiftHyperplanes(const WrenchHull& hull, const Vector6d& w_RO);

/// Which surface algorithm to run.
enum class SurfaceAlgorithm { kNaive, kPaper, kFast };

/// "naive", "paper", "fast".
const char* ToString(SurfaceAlgorithm algorithm);

/// Every algorithm, in the order names are listed in messages.
constexpr std::array<SurfaceAlgorithm, 3> AllValues(SurfaceAlgorithm) {
  return {SurfaceAlgorithm::kFast, SurfaceAlgorithm::kPaper, SurfaceAlgorithm::kNaive};
}

/// Parameters of ComputeSurface.
struct SurfaceParams {
  SurfaceAlgorithm algorithm = SurfaceAlgorithm::kFast;
  int buckets = 16;  ///< paper only: number N of hyperplane orderings (0 = no sorting)
  /// fast with cones: sets of at least this many points find each direction's worst point by
  /// branch and bound over the set's ball tree, sublinear in the mesh, instead of visiting the
  /// points by torque-arm bucket, which scans every point per direction; the same S up to
  /// rounding, ties to the same point. Without a DirectionCache only (a cache holds the
  /// buckets' order). Smaller sets, a box's 8 corners, visit every point (cheaper than either).
  int tree_min_points = 65;
};

/// S on a direction set.
struct Surface {
  /// S(u) per direction; +infinity where no disturbance point is eligible (S is open there).
  Eigen::VectorXd radius;
  /// Per direction the row of the DisturbanceSet attaining S(u), -1 where none is eligible.
  std::vector<int> worst_point;
  bool closed() const;  ///< true when every direction has an eligible point
};

/// Scratch buffers reused across calls (one per thread).
struct SurfaceWorkspace {
  /// paper: one hyperplane in a bucket's sorted order, with its bucket lower bound
  struct SortedPlane {
    double a_f[3], a_tau[3], beta, bound;
  };
  std::vector<SortedPlane> sorted;  // paper: N orderings of H hyperplanes
  std::vector<unsigned> keys, tmp_keys;
  std::vector<int> order, tmp_order;
  std::vector<std::pair<double, int>> by_arm;  // paper: eligible points by -|p x u|
  std::vector<double> uc;                      // fast: u . c_k per hyperplane
  std::vector<double> q;                       // fast: rows [c_k, t_k]
  std::vector<int> warm;        // fast: last maximiser per hyperplane (support on the hull)
  std::vector<int> point_warm;  // fast: last maximising hyperplane per point
  std::vector<int> node_warm;   // fast, tree: last maximising hyperplane per tree node
  std::vector<double> t_squared;  // fast, tree: |t_k|^2 per hyperplane
  std::vector<int> points;      // fast: eligible points of a direction
};

/// What the fast algorithm with cones derives from the object alone, per direction: the
/// disturbance points eligible for it in the order it visits them (torque-arm buckets |u x p|,
/// longest first; by row within a bucket). Built once per object, disturbance set and
/// direction set, it serves every grasp of that object with the same results (bit for bit) as
/// the scan it replaces, which costs about as much as building it.
struct DirectionCache {
  Points3 directions;        ///< the directions it was built for (checked on use)
  int num_points = 0;        ///< rows of the DisturbanceSet it was built for
  std::vector<int> offsets;  ///< D + 1: direction d's points are points[offsets[d], offsets[d+1])
  std::vector<int> points;   ///< eligible rows, in visiting order
  std::vector<int> bucket_ends;  ///< D x kArmBuckets: end of each bucket within the direction's run
  bool empty() const { return offsets.empty(); }
};

/// True when the fast algorithm finds the worst points of `set` over its tree
/// (SurfaceParams::tree_min_points; without a DirectionCache): a cache then only costs.
bool SurfaceUsesTree(const DisturbanceSet& set, const SurfaceParams& params);

/// Builds the cache of `set` and `directions` for the fast algorithm. Empty (ComputeSurface
/// then scans, as without it) when every point is eligible, the set is small (at most 64
/// points: no buckets) or it would hold more than `max_entries` points in all (about 4 bytes
/// each).
DirectionCache BuildDirectionCache(const DisturbanceSet& set,
                                   const Eigen::Ref<const Points3>& directions,
                                   long max_entries = 64L << 20);

/// A cache like BuildDirectionCache's that holds, per direction u, only the points eligible
/// for u that are farthest along `around` directions perpendicular to u (the worst point of
/// hyperplane k maximises p . (t_k x u)). ComputeSurface with it gives S over those points
/// alone: per direction an upper bound on S(u), for a cheap bound on the volume. Empty for the
/// sets BuildDirectionCache leaves empty.
DirectionCache BuildProbeCache(const DisturbanceSet& set,
                               const Eigen::Ref<const Points3>& directions, int around = 8);

/// Computes S(u) for every row of `directions` (unit vectors in O). `cache`, when given and not
/// empty, must have been built for this set and these directions (BuildDirectionCache); it is
/// used by the fast algorithm with cones only.
/// @pre every beta(k) > 0 (the offset is resistible) and `set` is not empty.
/// @throws std::invalid_argument if `cache` was built for other directions or another set.
Surface ComputeSurface(const Hyperplanes& planes, const DisturbanceSet& set,
                       const Eigen::Ref<const Points3>& directions, const SurfaceParams& params,
                       SurfaceWorkspace& workspace, const DirectionCache* cache = nullptr);

/// lambda*(u, p) of paper eq. 11 for one direction and point, by the O(H) loop
/// (+infinity if no hyperplane bounds the ray). The reference for the other algorithms.
double ComputeLambda(const Hyperplanes& planes, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& p_RV);

}  // namespace grasp::evaluator
