#include "evaluator/structured_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include <Eigen/LU>

namespace grasp::evaluator {
namespace {

constexpr int kDim = 6;
/// Most points the walk takes (two 64-bit words per point set).
constexpr int kMaxPoints = 128;
/// Most vertices of one contact polygon (one 64-bit word).
constexpr int kMaxPolygon = 64;
constexpr int kMinPoints = kDim + 1;
/// A point lies on a hyperplane within this times the largest |coordinate| (at least 1).
constexpr double kOnTolerance = 1e-10;
/// A direction is new to a point set when some point's residual exceeds this (same scale).
constexpr double kRankTolerance = 1e-9;
/// A facet's hyperplane is certified only when every coordinate column of its frame keeps more
/// than this (same scale) after the previous ones are removed: rounding of the points (about
/// 1e-16 of the scale) then moves its normal by about 1e-10, below the 1e-9 at which it is
/// compared with Qhull's. The stress run found facets of 6 points in a nearly 4-D position whose
/// normals the walk and Qhull computed 1.7e-8 apart.
constexpr double kConditionTolerance = 1e-6;
/// Contact polygons: planarity and distinct vertices, relative to the polygon's size.
constexpr double kPolygonTolerance = 1e-9;
/// Contact polygons: the smallest |sin| of a turning angle (strict convexity).
constexpr double kMinTurn = 1e-6;
/// Adjacent facets closer than this times merge_tolerance (unit normals) are not certified:
/// Qhull's path merges its simplices' normals closer than merge_tolerance, and those agree with
/// the facet's to far better than the margin.
constexpr double kMergeMargin = 1.5;
/// Most facets of one walk before it gives up (a runaway walk means inconsistent numerics).
constexpr int kMaxFacets = 1 << 20;

using Vec6 = Eigen::Matrix<double, kDim, 1>;
using Vec2 = Eigen::Vector2d;

/// Bits set in x (portable: without -mpopcnt the builtin is a library call).
inline int PopCount(uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return static_cast<int>((x * 0x0101010101010101ull) >> 56);
}

/// A set of point indices below kMaxPoints.
struct Mask {
  uint64_t lo = 0;
  uint64_t hi = 0;
  Mask() = default;
  Mask(uint64_t l, uint64_t h) : lo(l), hi(h) {}
  /// The members points[i] for the bits i of `bits`.
  Mask(uint32_t bits, const int* points, int count) {
    for (int i = 0; i < count; ++i) {
      if (bits >> i & 1) Set(points[i]);
    }
  }
  void Set(int i) {
    const uint64_t bit = uint64_t{1} << (i & 63), high = uint64_t{0} - (i >> 6);
    lo |= bit & ~high;
    hi |= bit & high;
  }
  bool Test(int i) const { return ((i < 64 ? lo : hi) >> (i & 63)) & 1; }
  bool Empty() const { return (lo | hi) == 0; }
  int Count() const { return PopCount(lo) + PopCount(hi); }
  /// Lowest member; @pre not empty.
  int First() const { return lo ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(hi); }
  Mask operator|(const Mask& o) const { return {lo | o.lo, hi | o.hi}; }
  Mask operator&(const Mask& o) const { return {lo & o.lo, hi & o.hi}; }
  Mask AndNot(const Mask& o) const { return {lo & ~o.lo, hi & ~o.hi}; }
  bool operator==(const Mask& o) const { return lo == o.lo && hi == o.hi; }
  bool operator!=(const Mask& o) const { return !(*this == o); }
  bool Contains(const Mask& o) const { return (o.lo & ~lo) == 0 && (o.hi & ~hi) == 0; }
  uint64_t Hash() const {
    const uint64_t h =
        lo * 0x9E3779B97F4A7C15ull ^ (hi + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
    return h ^ (h >> 31);
  }
};

/// Calls f(i) for every member, ascending.
template <typename F>
void ForEach(const Mask& m, F&& f) {
  for (uint64_t w = m.lo; w; w &= w - 1) f(__builtin_ctzll(w));
  for (uint64_t w = m.hi; w; w &= w - 1) f(64 + __builtin_ctzll(w));
}

/// Members start .. start + size - 1 of m as bits 0 .. size - 1 (size <= 64).
uint64_t Extract(const Mask& m, int start, int size) {
  uint64_t v;
  if (start == 0) {
    v = m.lo;
  } else if (start < 64) {
    v = (m.lo >> start) | (m.hi << (64 - start));
  } else {
    v = m.hi >> (start - 64);
  }
  return size == 64 ? v : v & ((uint64_t{1} << size) - 1);
}

/// The inverse of Extract: bits 0 .. size - 1 as members start .. start + size - 1.
Mask Deposit(uint64_t bits, int start) {
  Mask m;
  if (start == 0) {
    m.lo = bits;
  } else if (start < 64) {
    m.lo = bits << start;
    m.hi = bits >> (64 - start);
  } else {
    m.hi = bits << (start - 64);
  }
  return m;
}

/// One contact's polygon: points start .. start + size - 1 in cyclic order (a single point,
/// a segment, or a strictly convex polygon in a 2-D plane).
struct Group {
  int start = 0;
  int size = 0;
  uint64_t full = 0;  ///< bits 0 .. size - 1
  /// Polygons: the frame q0 + z1 (q1 - q0) + z2 (q2 - q0) by three of its points (global).
  int frame[3] = {0, 0, 0};
  std::vector<Vec2> z;            ///< frame coordinates of vertex j
  std::vector<Vec2> edge_normal;  ///< outward normal of edge j (vertex j to j + 1), frame coords
  std::vector<double> edge_offset;
  double area = 0.0;  ///< in frame coordinates
  int Next(int j) const { return j + 1 == size ? 0 : j + 1; }
  int Prev(int j) const { return j == 0 ? size - 1 : j - 1; }
};

/// The point set and its polygons, shared read-only by every walk.
struct Context {
  int n = 0;
  std::vector<Vec6> p;
  /// The points by coordinate: soa[d * stride + i] = p[i](d).
  std::vector<double> soa;
  int stride = 0;
  std::vector<int> group_of;
  std::vector<Group> groups;
  Mask all;
  double tol = 0.0;            ///< on-hyperplane tolerance
  double rank_tol = 0.0;       ///< new-direction tolerance
  double condition_tol = 0.0;  ///< a facet frame's smallest residual column (kConditionTolerance)
  double normal_gap = 0.0;
  bool volume = false;
};

/// Counters over all walks of one hull.
struct Stats {
  int pivots = 0;
  int dependent = 0;
};

enum class Kind { kVertex, kEdge, kPolygon };

/// A face of one contact polygon: a vertex a, an edge a -> b (cyclic order), or the polygon.
struct Feature {
  int group;
  Kind kind;
  int a;
  int b;
};

/// The features a face meets, and the number of affinely independent points they supply
/// (1 per vertex, 2 per edge, 3 per polygon).
struct FaceFeatures {
  int count = 0;
  int needed = 0;
  Feature f[kMaxPoints];
};

/// Splits the members of m by polygon; false when m meets a polygon in something that is not
/// one of its faces (numerically inconsistent input).
bool Classify(const Context& ctx, const Mask& m, FaceFeatures* out) {
  out->count = 0;
  out->needed = 0;
  Mask rest = m;
  while (!rest.Empty()) {
    const int g = ctx.group_of[rest.First()];
    const Group& group = ctx.groups[g];
    const uint64_t bits = Extract(m, group.start, group.size);
    rest = rest.AndNot(Deposit(group.full, group.start));
    const int c = PopCount(bits);
    Feature& f = out->f[out->count++];
    f.group = g;
    if (c == 1) {
      f.kind = Kind::kVertex;
      f.a = f.b = group.start + __builtin_ctzll(bits);
      out->needed += 1;
    } else if (c == 2) {
      const int i = __builtin_ctzll(bits), j = 63 - __builtin_clzll(bits);
      if (j == i + 1) {
        f.a = group.start + i;
        f.b = group.start + j;
      } else if (i == 0 && j == group.size - 1) {
        f.a = group.start + j;
        f.b = group.start + i;
      } else {
        return false;
      }
      f.kind = Kind::kEdge;
      out->needed += 2;
    } else if (c == group.size) {
      f.kind = Kind::kPolygon;
      f.a = f.b = group.start;
      out->needed += 3;
    } else {
      return false;
    }
  }
  return true;
}

/// Orthonormal directions a face's normals are orthogonal to (the normals of the faces it
/// lies in).
struct Constraints {
  Vec6 v[kDim];
  int count = 0;
};

/// v without its components along the orthonormal basis[0 .. count), twice for accuracy.
Vec6 Orthogonalize(Vec6 v, const Vec6* basis, int count) {
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < count; ++i) v -= basis[i].dot(v) * basis[i];
  }
  return v;
}

/// Fixed generic directions for the first facet's descent.
const Vec6 kGeneric[] = {
    (Vec6() << 0.5377, 1.8339, -2.2588, 0.8622, 0.3188, -1.3077).finished(),
    (Vec6() << -0.4336, 0.3426, 3.5784, 2.7694, -1.3499, 3.0349).finished(),
    (Vec6() << 0.7254, -0.0631, 0.7147, -0.2050, -0.1241, 1.4897).finished(),
    (Vec6() << 1.4090, 1.4172, 0.6715, -1.2075, 0.7172, 1.6302).finished(),
    (Vec6() << 0.4889, 1.0347, 0.7269, -0.3034, 0.2939, -0.7873).finished(),
    (Vec6() << 0.8884, -1.1471, -1.0689, -0.8095, -2.9443, 1.4384).finished(),
    (Vec6() << 0.3252, -0.7549, 1.3703, -1.7115, -0.1022, -0.2414).finished(),
    (Vec6() << 0.3192, 0.3129, -0.8649, -0.0301, -0.1649, 0.6277).finished(),
};
constexpr int kNumGeneric = sizeof(kGeneric) / sizeof(kGeneric[0]);

/// Greedily adds orthonormal directions spanned by the members of m (relative to member o) to
/// basis[0 .. *count), the largest residual first, while one exceeds rank_tol; the smallest
/// residual added goes to *min_residual when given.
void AddDirections(const Context& ctx, const Mask& m, int o, Vec6* basis, int* count,
                   double* min_residual = nullptr) {
  Vec6 residual[kMaxPoints];
  int n = 0;
  ForEach(m, [&](int p) {
    if (p != o) residual[n++] = Orthogonalize(ctx.p[p] - ctx.p[o], basis, *count);
  });
  while (*count < kDim) {
    double best = ctx.rank_tol * ctx.rank_tol;
    int pick = -1;
    for (int i = 0; i < n; ++i) {
      const double length = residual[i].squaredNorm();
      if (length > best) best = length, pick = i;
    }
    if (pick < 0) return;
    if (min_residual != nullptr) *min_residual = std::min(*min_residual, std::sqrt(best));
    const Vec6 q = Orthogonalize(residual[pick], basis, *count).normalized();
    basis[(*count)++] = q;
    for (int i = 0; i < n; ++i) residual[i] -= q.dot(residual[i]) * q;
  }
}

/// A join facet's affine frame: coordinate columns from its features (sigma_i for the weight
/// of feature i > 0, z for its edge or polygon coordinates), the refined normal, and the dual
/// rows giving each coordinate of a point.
struct Frame {
  Vec6 normal;
  Vec6 dual[kDim - 1];        ///< dual[r] . (w - origin) = coordinate r of w
  double det = 0.0;           ///< volume of the coordinate parallelotope
  double min_residual = 0.0;  ///< the smallest diagonal of R (the frame's conditioning)
  int origin = 0;             ///< the base feature's first point
  int sigma_row[kDim];        ///< per feature; -1 for the base feature (1 minus the others)
  int z_row[kDim];            ///< per feature; -1 for a vertex
  Vec6 base_sigma_grad;       ///< gradient of the base feature's weight
};

/// The frame of a join facet (features affinely independent) of a face whose normals are
/// orthogonal to `c`, its normal the one closest to `guide`; false when the columns are
/// (numerically) dependent.
bool BuildFrame(const Context& ctx, const FaceFeatures& feats, const Constraints& c,
                const Vec6& guide, Frame* frame) {
  Vec6 cols[kDim - 1];
  int count = 0;
  const auto origin_of = [&](const Feature& f) {
    return f.kind == Kind::kPolygon ? ctx.groups[f.group].frame[0] : f.a;
  };
  frame->origin = origin_of(feats.f[0]);
  const Vec6& o = ctx.p[frame->origin];
  for (int i = 0; i < feats.count; ++i) {
    const Feature& f = feats.f[i];
    if (i > 0) {
      frame->sigma_row[i] = count;
      cols[count++] = ctx.p[origin_of(f)] - o;
    } else {
      frame->sigma_row[i] = -1;
    }
    if (f.kind == Kind::kEdge) {
      frame->z_row[i] = count;
      cols[count++] = ctx.p[f.b] - ctx.p[f.a];
    } else if (f.kind == Kind::kPolygon) {
      const int* q = ctx.groups[f.group].frame;
      frame->z_row[i] = count;
      cols[count++] = ctx.p[q[1]] - ctx.p[q[0]];
      cols[count++] = ctx.p[q[2]] - ctx.p[q[0]];
    } else {
      frame->z_row[i] = -1;
    }
  }
  const int coordinates = count;  // the facet's dimension
  // Gram-Schmidt of the coordinate columns, then the constraints: Q R = [cols, c]; a column
  // that loses more than half its length is orthogonalized a second time
  Vec6 q[kDim - 1];
  double r[kDim - 1][kDim - 1];
  for (int j = 0; j < c.count; ++j) cols[count++] = c.v[j];
  for (int j = 0; j < count; ++j) {
    // classical Gram-Schmidt: the projections are independent (short dependency chains)
    Vec6 v = cols[j];
    const double before = v.squaredNorm();
    for (int i = 0; i < j; ++i) r[i][j] = q[i].dot(cols[j]);
    for (int i = 0; i < j; ++i) v -= r[i][j] * q[i];
    double length2 = v.squaredNorm();
    if (length2 < 0.25 * before) {
      double d[kDim - 1];
      for (int i = 0; i < j; ++i) d[i] = q[i].dot(v);
      for (int i = 0; i < j; ++i) {
        r[i][j] += d[i];
        v -= d[i] * q[i];
      }
      length2 = v.squaredNorm();
    }
    const double length = std::sqrt(length2);
    if (!(length > ctx.rank_tol)) return false;
    r[j][j] = length;
    q[j] = v * (1.0 / length);
  }
  // the normal: the guide (the pivot's hyperplane, close) without its components in the span
  Vec6 normal = guide;
  double along[kDim - 1];
  for (int i = 0; i < count; ++i) along[i] = q[i].dot(guide);
  for (int i = 0; i < count; ++i) normal -= along[i] * q[i];
  double length = normal.norm();
  if (length < 0.5) {
    normal = Orthogonalize(normal, q, count);
    length = normal.norm();
  }
  if (!(length > 0.1)) {
    // the guide was (nearly) in the span: any direction orthogonal to it
    for (int k = 0; k < kNumGeneric && !(length > 0.5); ++k) {
      normal = Orthogonalize(kGeneric[k].normalized(), q, count);
      length = normal.norm();
    }
    if (!(length > 0.1)) return false;
    if (normal.dot(guide) < 0.0) normal = -normal;
  }
  frame->normal = normal * (1.0 / length);
  // dual rows: R^-1 Q^T of the coordinate columns alone (they lie in the face, orthogonal to
  // the constraints)
  for (int i = coordinates - 1; i >= 0; --i) {
    Vec6 row = q[i];
    for (int k = i + 1; k < coordinates; ++k) row -= r[i][k] * frame->dual[k];
    frame->dual[i] = row * (1.0 / r[i][i]);
  }
  frame->det = 1.0;
  frame->min_residual = std::numeric_limits<double>::infinity();
  for (int i = 0; i < coordinates; ++i) {
    frame->det *= r[i][i];
    frame->min_residual = std::min(frame->min_residual, r[i][i]);
  }
  frame->base_sigma_grad = Vec6::Zero();
  for (int i = 1; i < feats.count; ++i) frame->base_sigma_grad -= frame->dual[frame->sigma_row[i]];
  return true;
}

/// A facet of the face being walked.
struct WalkFacet {
  Mask on;      ///< points on its hyperplane
  Vec6 normal;  ///< unit, outward, orthogonal to the walk's constraints
  double offset = 0.0;
  double volume = 0.0;  ///< (level - 1)-volume when wanted
  int pending = -1;     ///< head of the links into it, not yet matched
  bool processed = false;
};

/// A ridge crossed from facet `from` into facet `to`.
struct Link {
  int from = 0;
  int to = 0;
  Mask ridge;
  int next = -1;  ///< next pending link into `to`
  bool matched = false;
};

/// Open-addressing map from point sets to facet ids.
class FacetTable {
 public:
  /// Empties the table, keeping room for at least `expected` sets (and what it has grown to).
  void Reset(int expected) {
    int capacity = std::max<int>(16, static_cast<int>(ids_.size()));
    while (capacity < 2 * expected) capacity *= 2;
    keys_.resize(capacity);
    ids_.assign(capacity, -1);
    size_ = 0;
  }
  int Find(const Mask& m) const {
    const uint64_t mask = keys_.size() - 1;
    for (uint64_t i = m.Hash() & mask;; i = (i + 1) & mask) {
      if (ids_[i] < 0) return -1;
      if (keys_[i] == m) return ids_[i];
    }
  }
  void Insert(const Mask& m, int id) {
    if (2 * (size_ + 1) > static_cast<int>(keys_.size())) Grow();
    const uint64_t mask = keys_.size() - 1;
    uint64_t i = m.Hash() & mask;
    while (ids_[i] >= 0) i = (i + 1) & mask;
    keys_[i] = m;
    ids_[i] = id;
    ++size_;
  }

 private:
  void Grow() {
    std::vector<Mask> keys;
    std::vector<int> ids;
    keys.swap(keys_);
    ids.swap(ids_);
    keys_.assign(2 * keys.size(), Mask());
    ids_.assign(2 * keys.size(), -1);
    size_ = 0;
    for (size_t i = 0; i < keys.size(); ++i) {
      if (ids[i] >= 0) Insert(keys[i], ids[i]);
    }
  }
  std::vector<Mask> keys_;
  std::vector<int> ids_;
  int size_ = 0;
};

/// A face's facets (points, normals within the face, offsets, volumes) and its volume.
struct FaceResult {
  std::vector<WalkFacet> facets;
  double volume = 0.0;
};

/// Volume of the simplex spanned by the members of m, in its own dimension (1 for a point).
double SimplexVolume(const Context& ctx, const Mask& m) {
  Vec6 directions[kDim];
  int dims = 0;
  const int first = m.First();
  double volume = 1.0;
  ForEach(m, [&](int p) {
    if (p == first) return;
    const Vec6 w = Orthogonalize(ctx.p[p] - ctx.p[first], directions, dims);
    const double length = w.norm();
    if (!(length > 0.0)) {
      volume = 0.0;
      return;
    }
    directions[dims++] = w / length;
    volume *= length / dims;
  });
  return volume;
}

/// Outcome of FewDependencies.
enum class FewStatus { kDone, kNotHandled, kFailed };

/// The facets of a face whose v points span r = v - 1 - k dimensions with k = 1 or 2 affine
/// dependencies (a dependent facet of four edges, say), by its Gale diagram instead of a walk:
/// a subset is a face's complement iff the origin lies in the relative interior of the convex
/// hull of its Gale vectors, so the facets are the complements of the minimal such subsets (a
/// zero vector, two opposite vectors, or (k = 2) three around the origin). `c` are the
/// orthonormal normals of the faces the face lies in (6 - r of them). Fills the facets
/// (points, outward unit normals within the face, offsets) and, when wanted, the face's volume
/// (k = 1: the simplices dropping one point of positive coefficient triangulate it; k = 2:
/// pyramids over its facets); kNotHandled for other k.
FewStatus FewDependencies(const Context& ctx, const Mask& on, const Constraints& c, bool volume,
                          FaceResult* out) {
  // at most 8 points: r <= 5 dimensions and k <= 2 dependencies
  constexpr int kMaxFew = kDim + 2;
  const int r = kDim - c.count;
  const int v = on.Count();
  const int k = v - 1 - r;
  if (k < 1 || k > 2) return FewStatus::kNotHandled;
  int points[kMaxFew];
  int n = 0;
  ForEach(on, [&](int p) { points[n++] = p; });
  // an affinely independent basis: the first point, then the largest residual each time;
  // Gram-Schmidt of the chosen differences gives their dual rows (coordinates in the face)
  const int o = points[0];
  int chosen[kDim];
  bool used[kMaxFew] = {true};
  Vec6 q[kDim], basis[kDim], dual[kDim];
  std::copy(c.v, c.v + c.count, q);
  double rr[kDim][kDim] = {};
  for (int j = 0; j < r; ++j) {
    int pick = -1;
    double best = ctx.rank_tol;
    for (int i = 1; i < v; ++i) {
      if (used[i]) continue;
      const double length = Orthogonalize(ctx.p[points[i]] - ctx.p[o], q, c.count + j).norm();
      if (length > best) best = length, pick = i;
    }
    if (pick < 0) return FewStatus::kFailed;
    used[pick] = true;
    chosen[j] = pick;
    Vec6 w = ctx.p[points[pick]] - ctx.p[o];
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < j; ++i) {
        const double d = basis[i].dot(w);
        rr[i][j] += d;
        w -= d * basis[i];
      }
    }
    w = Orthogonalize(w, c.v, c.count);
    rr[j][j] = w.norm();
    basis[j] = w / rr[j][j];
    q[c.count + j] = basis[j];
  }
  for (int i = r - 1; i >= 0; --i) {
    Vec6 row = basis[i];
    for (int j = i + 1; j < r; ++j) row -= rr[i][j] * dual[j];
    dual[i] = row / rr[i][i];
  }
  // coordinates of every point, and the k dependencies (coefficient 1 on a point off the basis)
  double mu[kMaxFew][kDim];
  for (int i = 0; i < v; ++i) {
    const Vec6 d = ctx.p[points[i]] - ctx.p[o];
    for (int j = 0; j < r; ++j) mu[i][j] = dual[j].dot(d);
  }
  double gale[kMaxFew][2] = {};
  for (int i = 1, t = 0; i < v; ++i) {
    if (used[i]) continue;
    double sum = 0.0;
    for (int j = 0; j < r; ++j) {
      gale[chosen[j]][t] = -mu[i][j];
      sum += mu[i][j];
    }
    gale[0][t] = sum - 1.0;
    gale[i][t] = 1.0;
    ++t;
  }
  double norm[kMaxFew], scale = 0.0;
  for (int i = 0; i < v; ++i) {
    norm[i] = std::sqrt(gale[i][0] * gale[i][0] + gale[i][1] * gale[i][1]);
    scale = std::max(scale, norm[i]);
  }
  const double zero = kOnTolerance * scale;
  const auto cross = [&](int i, int j) {
    return gale[i][0] * gale[j][1] - gale[i][1] * gale[j][0];
  };
  const auto opposite = [&](int i, int j) {
    return std::abs(cross(i, j)) <= kOnTolerance * norm[i] * norm[j] &&
           gale[i][0] * gale[j][0] + gale[i][1] * gale[j][1] < 0.0;
  };
  // the minimal subsets around the origin (by position in points): a zero vector, two
  // opposite ones, three around the origin
  uint32_t complements[128];
  int num = 0;
  for (int i = 0; i < v; ++i) {
    if (norm[i] <= zero) complements[num++] = 1u << i;
  }
  for (int i = 0; i < v; ++i) {
    for (int j = i + 1; j < v; ++j) {
      if (norm[i] > zero && norm[j] > zero && opposite(i, j)) {
        complements[num++] = (1u << i) | (1u << j);
      }
    }
  }
  if (k == 2) {
    const double margin = kOnTolerance * scale * scale;
    for (int i = 0; i < v; ++i) {
      for (int j = i + 1; j < v; ++j) {
        for (int l = j + 1; l < v; ++l) {
          if (norm[i] <= zero || norm[j] <= zero || norm[l] <= zero || opposite(i, j) ||
              opposite(i, l) || opposite(j, l)) {
            continue;
          }
          const double a = cross(i, j), b = cross(j, l), e = cross(l, i);
          if ((a > margin && b > margin && e > margin) ||
              (a < -margin && b < -margin && e < -margin)) {
            complements[num++] = (1u << i) | (1u << j) | (1u << l);
          }
        }
      }
    }
  }
  if (num < r + 1) return FewStatus::kFailed;
  // each facet's hyperplane: an affine functional h . mu vanishing on its points (found in the
  // face's coordinates), its gradient dual^T h, checked against every point
  out->facets.clear();
  for (int f = 0; f < num; ++f) {
    int members[kMaxFew], m = 0, removed = -1;
    for (int i = 0; i < v; ++i) {
      if (complements[f] >> i & 1) {
        removed = i;
      } else {
        members[m++] = i;
      }
    }
    double directions[kDim][kDim];
    int dims = 0;
    for (int i = 1; i < m && dims < r - 1; ++i) {
      double w[kDim];
      for (int j = 0; j < r; ++j) w[j] = mu[members[i]][j] - mu[members[0]][j];
      for (int pass = 0; pass < 2; ++pass) {
        for (int e = 0; e < dims; ++e) {
          double d = 0.0;
          for (int j = 0; j < r; ++j) d += directions[e][j] * w[j];
          for (int j = 0; j < r; ++j) w[j] -= d * directions[e][j];
        }
      }
      double length = 0.0;
      for (int j = 0; j < r; ++j) length += w[j] * w[j];
      length = std::sqrt(length);
      if (length > kRankTolerance) {
        for (int j = 0; j < r; ++j) directions[dims][j] = w[j] / length;
        ++dims;
      }
    }
    if (dims != r - 1) return FewStatus::kFailed;
    // h: the removed point's offset without its components along the facet
    double h[kDim];
    for (int j = 0; j < r; ++j) h[j] = mu[members[0]][j] - mu[removed][j];
    for (int pass = 0; pass < 2; ++pass) {
      for (int e = 0; e < dims; ++e) {
        double d = 0.0;
        for (int j = 0; j < r; ++j) d += directions[e][j] * h[j];
        for (int j = 0; j < r; ++j) h[j] -= d * directions[e][j];
      }
    }
    Vec6 gradient = Vec6::Zero();
    for (int j = 0; j < r; ++j) gradient += h[j] * dual[j];
    const double length = gradient.norm();
    if (!(length > 0.0)) return FewStatus::kFailed;
    WalkFacet facet;
    facet.normal = gradient / length;
    facet.offset = facet.normal.dot(ctx.p[points[members[0]]]);
    for (int i = 0; i < v; ++i) {
      const double d = facet.normal.dot(ctx.p[points[i]]) - facet.offset;
      if (d > ctx.tol) return FewStatus::kFailed;
      if (d >= -ctx.tol) facet.on.Set(points[i]);
    }
    if (facet.on != on.AndNot(Mask(complements[f], points, v))) return FewStatus::kFailed;
    facet.processed = true;
    out->facets.push_back(facet);
  }
  out->volume = 0.0;
  if (!volume) return FewStatus::kDone;
  if (k == 1) {
    // the simplices without one point of positive coefficient triangulate the face
    for (int drop = 0; drop < v; ++drop) {
      if (gale[drop][0] > zero)
        out->volume += SimplexVolume(ctx, on.AndNot(Mask(1u << drop, points, v)));
    }
    return FewStatus::kDone;
  }
  // k = 2: pyramids from the centroid over the facets (faces with at most two dependencies)
  Vec6 centre = Vec6::Zero();
  for (int i = 0; i < v; ++i) centre += ctx.p[points[i]];
  centre /= v;
  for (const WalkFacet& facet : out->facets) {
    double base;
    if (facet.on.Count() == r) {
      base = SimplexVolume(ctx, facet.on);
    } else {
      Constraints inner = c;
      inner.v[inner.count++] = facet.normal;
      FaceResult face;
      if (FewDependencies(ctx, facet.on, inner, true, &face) != FewStatus::kDone) {
        return FewStatus::kFailed;
      }
      base = face.volume;
    }
    out->volume += (facet.offset - facet.normal.dot(centre)) * base / r;
  }
  return FewStatus::kDone;
}

/// Scratch of the walk at one level, kept per thread between hulls (no allocation once warm;
/// one walk per level is active at a time).
struct WalkBuffers {
  std::vector<int> points;
  std::vector<double> x;
  std::vector<WalkFacet> facets;
  std::vector<Link> links;
  FacetTable table;
};

WalkBuffers& BuffersFor(int level) {
  thread_local WalkBuffers buffers[kDim + 1];
  return buffers[level];
}

/// Faces walked inside dependent facets, by their points (a ridge or lower face shared by
/// several dependent facets is walked once). Kept per thread between hulls.
class FaceCache {
 public:
  void Reset() {
    index_.Reset(64);
    used_ = 0;
  }
  const FaceResult* Find(const Mask& m) const {
    const int i = index_.Find(m);
    return i < 0 ? nullptr : &results_[i];
  }
  /// A new (empty) entry for m: its index for At (references do not survive the next Add).
  int Add(const Mask& m) {
    if (used_ == static_cast<int>(results_.size())) results_.emplace_back();
    results_[used_].facets.clear();
    results_[used_].volume = 0.0;
    index_.Insert(m, used_);
    return used_++;
  }
  FaceResult& At(int i) { return results_[i]; }

 private:
  FacetTable index_;
  std::vector<FaceResult> results_;
  int used_ = 0;
};

FaceCache& Cache() {
  thread_local FaceCache cache;
  return cache;
}

/// Gift wrapping of one face: the facets of conv(points of `subset`), a set spanning `level`
/// (2 to 6) dimensions whose directions are orthogonal to the constraints. The top walk (level
/// 6, the whole set) prunes its ratio tests with the polygons and derives each new facet's
/// points from the features; walks inside dependent facets test every point; a 2-D face is a
/// planar hull.
class Walker {
 public:
  Walker(const Context& ctx, Stats* stats, const Mask& subset, int level, const Constraints& c,
         bool top)
      : ctx_(ctx),
        stats_(stats),
        subset_(subset),
        level_(level),
        c_(c),
        top_(top),
        buffers_(BuffersFor(level)),
        points_(buffers_.points),
        x_(buffers_.x),
        facets_(buffers_.facets),
        links_(buffers_.links),
        table_(buffers_.table) {
    points_.clear();
    ForEach(subset, [&](int p) { points_.push_back(p); });
    x_.assign(ctx.n, 0.0);
    facets_.clear();
    links_.clear();
  }

  /// Walks every facet; false when uncertified (why() says why).
  bool Run() {
    if (level_ == 2) return Polygon();
    table_.Reset(top_ ? 1024 : 32);
    if (!InitialFacet()) return false;
    for (int id = 0; id < static_cast<int>(facets_.size()); ++id) {
      if (!Process(id)) return false;
    }
    // every ridge crossed from both sides; adjacent facets clearly apart
    for (const Link& link : links_) {
      if (!link.matched) return Fail("a ridge was crossed from one side only");
      if ((facets_[link.from].normal - facets_[link.to].normal).squaredNorm() <
          ctx_.normal_gap * ctx_.normal_gap) {
        return Fail("two adjacent facets are nearly coplanar");
      }
    }
    if (ctx_.volume) {
      Vec6 centre = Vec6::Zero();
      for (int p : points_) centre += ctx_.p[p];
      centre /= static_cast<double>(points_.size());
      volume_ = 0.0;
      for (const WalkFacet& f : facets_) volume_ += (f.offset - f.normal.dot(centre)) * f.volume;
      volume_ /= level_;
    }
    return true;
  }

  const std::vector<WalkFacet>& facets() const { return facets_; }
  const std::vector<Link>& links() const { return links_; }
  double volume() const { return volume_; }
  const char* why() const { return why_; }

 private:
  bool Fail(const char* why) {
    why_ = why;
    return false;
  }

  /// A 2-D face: its edges, by a planar hull (monotone chain; points within the tolerance
  /// of an edge's line are on that edge).
  bool Polygon() {
    Vec6 basis[kDim];
    int count = c_.count;
    std::copy(c_.v, c_.v + c_.count, basis);
    AddDirections(ctx_, subset_, points_.front(), basis, &count);
    if (count != c_.count + 2) return Fail("a 2-D face does not span a plane");
    const Vec6& u = basis[c_.count];
    const Vec6& v = basis[c_.count + 1];
    struct Planar {
      double s, t;
      int p;
    };
    Planar planar[kMaxPoints];
    const int n = static_cast<int>(points_.size());
    for (int i = 0; i < n; ++i) {
      const Vec6& w = ctx_.p[points_[i]];
      planar[i] = {u.dot(w), v.dot(w), points_[i]};
    }
    std::sort(planar, planar + n, [](const Planar& a, const Planar& b) {
      return a.s < b.s || (a.s == b.s && a.t < b.t);
    });
    // counter-clockwise hull; a point within the tolerance of the line of its neighbours is
    // dropped
    const double tol = ctx_.tol;
    const auto left = [tol](const Planar& o, const Planar& a, const Planar& b) {
      const double cross = (a.s - o.s) * (b.t - o.t) - (a.t - o.t) * (b.s - o.s);
      return cross > tol * std::hypot(b.s - o.s, b.t - o.t);
    };
    int hull[2 * kMaxPoints + 1];
    int k = 0;
    for (int i = 0; i < n; ++i) {
      while (k >= 2 && !left(planar[hull[k - 2]], planar[hull[k - 1]], planar[i])) --k;
      hull[k++] = i;
    }
    for (int i = n - 2, lower = k + 1; i >= 0; --i) {
      while (k >= lower && !left(planar[hull[k - 2]], planar[hull[k - 1]], planar[i])) --k;
      hull[k++] = i;
    }
    const int corners = k - 1;
    if (corners < 3) return Fail("a 2-D face is flat");
    volume_ = 0.0;
    for (int i = 0; i < corners; ++i) {
      const Planar& a = planar[hull[i]];
      const Planar& b = planar[hull[i + 1]];
      volume_ += 0.5 * (a.s * b.t - a.t * b.s);
      const double ds = b.s - a.s, dt = b.t - a.t, length = std::hypot(ds, dt);
      WalkFacet edge;
      edge.normal = (dt / length) * u - (ds / length) * v;
      edge.offset = edge.normal.dot(ctx_.p[a.p]);
      double worst = -std::numeric_limits<double>::infinity();
      for (int p : points_) {
        const double d = edge.normal.dot(ctx_.p[p]) - edge.offset;
        worst = std::max(worst, d);
        if (std::abs(d) <= tol) edge.on.Set(p);
      }
      if (worst > tol || !edge.on.Test(a.p) || !edge.on.Test(b.p)) {
        return Fail("a 2-D face's hull does not support its points");
      }
      edge.volume = length;
      edge.processed = true;
      facets_.push_back(edge);
    }
    return true;
  }

  /// Points of the subset within the tolerance of the hyperplane a . w = beta.
  Mask OnSet(const Vec6& a, double beta) const {
    Mask on;
    for (int p : points_) {
      if (std::abs(a.dot(ctx_.p[p]) - beta) <= ctx_.tol) on.Set(p);
    }
    return on;
  }

  /// The first facet: the hyperplane of a generic direction through the extreme point, rotated
  /// about its contact set until that spans level - 1 dimensions.
  bool InitialFacet() {
    Vec6 a = Vec6::Zero();
    for (int k = 0; k < kNumGeneric && !(a.norm() > 0.1); ++k) {
      a = Orthogonalize(kGeneric[k].normalized(), c_.v, c_.count);
    }
    a.normalize();
    double beta = -std::numeric_limits<double>::infinity();
    for (int p : points_) beta = std::max(beta, a.dot(ctx_.p[p]));
    Mask on = OnSet(a, beta);
    Vec6 basis[kDim];
    int count = 0;
    const auto span = [&](const Mask& m) {
      count = c_.count;
      std::copy(c_.v, c_.v + c_.count, basis);
      AddDirections(ctx_, m, m.First(), basis, &count);
      return count - c_.count;
    };
    int dim = span(on);
    int generic = 1;
    while (dim < level_ - 1) {
      // rotate about the contact set towards b, orthogonal to it, to a and to the constraints
      basis[count] = a;
      Vec6 b = Vec6::Zero();
      for (; generic < kNumGeneric + kDim && !(b.norm() > 0.1); ++generic) {
        const Vec6 g = generic < kNumGeneric ? kGeneric[generic].normalized()
                                             : Vec6(Vec6::Unit(generic - kNumGeneric));
        b = Orthogonalize(g, basis, count + 1);
      }
      if (!(b.norm() > 0.1)) return Fail("no rotation direction for the first facet");
      b.normalize();
      const double beta_b = b.dot(ctx_.p[on.First()]);
      int best = -1;
      double best_x = 0.0, best_y = 0.0;
      for (int p : points_) {
        if (on.Test(p)) continue;
        const double x = a.dot(ctx_.p[p]) - beta, y = b.dot(ctx_.p[p]) - beta_b;
        if (!(x < -ctx_.tol)) continue;
        if (best < 0 || y * -best_x > best_y * -x) best = p, best_x = x, best_y = y;
      }
      if (best < 0) return Fail("the points are flat");
      const double rho = std::sqrt(best_x * best_x + best_y * best_y);
      const Vec6 a_new = (best_y * a - best_x * b) / rho;
      beta = (best_y * beta - best_x * beta_b) / rho;
      a = a_new.normalized();
      on = OnSet(a, beta);
      if (!on.Test(best)) return Fail("the first facet lost its pivot point");
      const int new_dim = span(on);
      if (new_dim <= dim) return Fail("the first facet's rotation gained no dimension");
      dim = new_dim;
      generic = 1;
    }
    if (dim != level_ - 1) return Fail("the first facet has the wrong dimension");
    if (on == subset_) return Fail("the points are flat");
    WalkFacet f;
    f.on = on;
    f.normal = a;
    f.offset = beta;
    facets_.push_back(f);
    table_.Insert(on, 0);
    return true;
  }

  /// Refines, verifies and crosses every ridge of facet `id`.
  bool Process(int id) {
    const Mask on = facets_[id].on;
    const Vec6 guide = facets_[id].normal;
    FaceFeatures feats;
    if (!Classify(ctx_, on, &feats)) return Fail("a facet meets a contact polygon in no face");
    const bool join = feats.needed == level_;
    Frame frame;
    Vec6 a;
    if (join) {
      if (!BuildFrame(ctx_, feats, c_, guide, &frame)) {
        return Fail("a facet's features are dependent");
      }
      if (frame.min_residual <= ctx_.condition_tol) {
        return Fail("a facet's hyperplane is ill-conditioned");
      }
      a = frame.normal;
    } else {
      if (top_) ++stats_->dependent;
      Vec6 basis[kDim];
      int count = c_.count;
      std::copy(c_.v, c_.v + c_.count, basis);
      double min_residual = std::numeric_limits<double>::infinity();
      AddDirections(ctx_, on, on.First(), basis, &count, &min_residual);
      if (count != kDim - 1) return Fail("a facet does not span its hyperplane");
      if (min_residual <= ctx_.condition_tol) {
        return Fail("a facet's hyperplane is ill-conditioned");
      }
      a = Orthogonalize(guide, basis, count);
      if (!(a.norm() > 0.5)) return Fail("a facet's normal moved");
      a.normalize();
    }
    double beta = 0.0;
    if (!Verify(on, a, &beta)) return false;
    facets_[id].normal = a;
    facets_[id].offset = beta;
    facets_[id].processed = true;
    if (!join) return ProcessDependent(id);
    // ridges from the features; the top walk's candidates: what each feature's face allows
    // (its polygon neighbours), all points of untouched polygons
    Mask base, own[kDim];
    const Mask off = subset_.AndNot(on);
    if (top_) {
      Mask touched;
      for (int i = 0; i < feats.count; ++i) {
        const Group& group = ctx_.groups[feats.f[i].group];
        touched = touched | Deposit(group.full, group.start);
        own[i] = FaceCandidates(feats.f[i]).AndNot(on);
        base = base | own[i];
      }
      base = base | ctx_.all.AndNot(touched);
    }
    const auto single = [](int p) {
      Mask m;
      m.Set(p);
      return m;
    };
    // the ridges by index (a vertex's, an edge's two, a polygon's edges), those crossed from
    // their other side already marked
    int first[kDim];
    int total = 0;
    for (int i = 0; i < feats.count; ++i) {
      first[i] = total;
      const Kind kind = feats.f[i].kind;
      total += kind == Kind::kVertex ? 1
               : kind == Kind::kEdge ? 2
                                     : ctx_.groups[feats.f[i].group].size;
    }
    Mask resolved;
    for (int l = facets_[id].pending; l >= 0; l = links_[l].next) {
      const int r = RidgeIndex(feats, first, on, links_[l].ridge);
      if (r < 0 || resolved.Test(r)) return Fail("a facet was entered across none of its ridges");
      resolved.Set(r);
      links_[l].matched = true;
    }
    for (int i = 0; i < feats.count; ++i) {
      const Feature& f = feats.f[i];
      const Group& group = ctx_.groups[f.group];
      const Mask others = top_ ? base.AndNot(own[i]) : off;
      const int r = first[i];
      switch (f.kind) {
        case Kind::kVertex: {
          if (resolved.Test(r)) break;
          const Mask ridge = on.AndNot(single(f.a));
          const Mask candidates = top_ ? others | Deposit(group.full, group.start).AndNot(on) : off;
          if (!CrossJoinRidge(id, ridge, frame, f, i, 0, 0, candidates)) return false;
          break;
        }
        case Kind::kEdge: {
          if (!resolved.Test(r)) {
            const int before_a = group.start + group.Prev(f.a - group.start);
            const Mask candidates = top_ ? (others | single(before_a)).AndNot(on) : off;
            if (!CrossJoinRidge(id, on.AndNot(single(f.b)), frame, f, i, 1, 0, candidates)) {
              return false;
            }
          }
          if (!resolved.Test(r + 1)) {
            const int after_b = group.start + group.Next(f.b - group.start);
            const Mask candidates = top_ ? (others | single(after_b)).AndNot(on) : off;
            if (!CrossJoinRidge(id, on.AndNot(single(f.a)), frame, f, i, 2, 0, candidates)) {
              return false;
            }
          }
          break;
        }
        case Kind::kPolygon: {
          for (int j = 0; j < group.size; ++j) {
            if (resolved.Test(r + j)) continue;
            const uint64_t keep = (uint64_t{1} << j) | (uint64_t{1} << group.Next(j));
            const Mask ridge = on.AndNot(Deposit(group.full & ~keep, group.start));
            if (!CrossJoinRidge(id, ridge, frame, f, i, 3, j, others)) return false;
          }
          break;
        }
      }
    }
    if (ctx_.volume) {
      double factor = std::abs(frame.det);
      for (int i = 0; i < feats.count; ++i) {
        if (feats.f[i].kind == Kind::kPolygon) factor *= 2.0 * ctx_.groups[feats.f[i].group].area;
      }
      for (int k = 2; k < level_; ++k) factor /= k;
      facets_[id].volume = factor;
    }
    return true;
  }

  /// The index of `ridge` among the ridges of a join facet (points `on`, features `feats`,
  /// feature i's first ridge first[i]); -1 when it is none of them.
  int RidgeIndex(const FaceFeatures& feats, const int* first, const Mask& on,
                 const Mask& ridge) const {
    if (!on.Contains(ridge)) return -1;
    const Mask dropped = on.AndNot(ridge);
    if (dropped.Empty()) return -1;
    const int p = dropped.First();
    const int g = ctx_.group_of[p];
    int i = 0;
    while (i < feats.count && feats.f[i].group != g) ++i;
    if (i == feats.count) return -1;
    const Feature& f = feats.f[i];
    const Group& group = ctx_.groups[g];
    const int count = dropped.Count();
    switch (f.kind) {
      case Kind::kVertex:
        return count == 1 ? first[i] : -1;
      case Kind::kEdge:
        if (count != 1) return -1;
        return p == f.b ? first[i] : first[i] + 1;
      case Kind::kPolygon: {
        if (count != group.size - 2) return -1;
        const uint64_t kept = Extract(ridge, group.start, group.size);
        for (int j = 0; j < group.size; ++j) {
          if (kept == ((uint64_t{1} << j) | (uint64_t{1} << group.Next(j)))) return first[i] + j;
        }
        return -1;
      }
    }
    return -1;
  }

  /// The polygon points next to a face f of its polygon, outside f: a vertex's two
  /// neighbours, the vertex after an edge.
  Mask FaceCandidates(const Feature& f) const {
    const Group& group = ctx_.groups[f.group];
    Mask m;
    if (f.kind == Kind::kVertex) {
      m.Set(group.start + group.Prev(f.a - group.start));
      m.Set(group.start + group.Next(f.a - group.start));
    } else if (f.kind == Kind::kEdge) {
      m.Set(group.start + group.Next(f.b - group.start));
    }
    return m;
  }

  /// Offset of the facet with normal a through `on` (their mean), then the certificate: every
  /// point of the subset on or below it, and on it exactly when in `on`.
  bool Verify(const Mask& on, const Vec6& a, double* beta) {
    double* x = x_.data();
    if (top_) {
      const int n = ctx_.n, s = ctx_.stride;
      const double* q = ctx_.soa.data();
      for (int i = 0; i < n; ++i) {
        x[i] = a(0) * q[i] + a(1) * q[s + i] + a(2) * q[2 * s + i] + a(3) * q[3 * s + i] +
               a(4) * q[4 * s + i] + a(5) * q[5 * s + i];
      }
    } else {
      for (int p : points_) x[p] = a.dot(ctx_.p[p]);
    }
    double sum = 0.0;
    ForEach(on, [&](int p) { sum += x[p]; });
    *beta = sum / on.Count();
    const double tol = ctx_.tol;
    double worst = -std::numeric_limits<double>::infinity();
    int near = 0;  // points within the tolerance below, or above
    const auto check = [&](int p) {
      const double d = x[p] -= *beta;
      worst = std::max(worst, d);
      near += d >= -tol;
    };
    if (top_) {
      for (int i = 0; i < ctx_.n; ++i) check(i);
    } else {
      for (int p : points_) check(p);
    }
    if (worst > tol) return Fail("a facet does not support the points");
    bool inside = true;
    ForEach(on, [&](int p) { inside = inside && x[p] >= -tol; });
    if (!inside || near != on.Count()) return Fail("a facet's points differ from its features");
    return true;
  }

  /// A facet whose features are dependent: its ridges from a walk inside it.
  bool ProcessDependent(int id) {
    const Mask on = facets_[id].on;
    const FaceResult* face = Cache().Find(on);
    if (face == nullptr) {
      Constraints inner = c_;
      inner.v[inner.count++] = facets_[id].normal;
      const int slot = Cache().Add(on);
      const FewStatus few = FewDependencies(ctx_, on, inner, ctx_.volume, &Cache().At(slot));
      if (few == FewStatus::kFailed) return Fail("a dependent facet's Gale diagram is ambiguous");
      if (few == FewStatus::kNotHandled) {
        Walker walker(ctx_, stats_, on, level_ - 1, inner, false);
        if (!walker.Run()) return Fail(walker.why());
        Cache().At(slot).facets = walker.facets();
        Cache().At(slot).volume = walker.volume();
      }
      face = &Cache().At(slot);
    }
    const Mask off = subset_.AndNot(on);
    for (const WalkFacet& ridge : face->facets) {
      if (MatchPending(id, ridge.on)) continue;
      const Mask candidates = top_ ? RidgeCandidates(on, ridge.on) : off;
      if (!CrossRidge(id, ridge.on, ridge.normal, ridge.offset, 1.0, candidates)) return false;
    }
    facets_[id].volume = face->volume;
    return true;
  }

  /// The top walk's candidates beyond a ridge of facet `on`, by polygon: none where the ridge
  /// holds the polygon, the neighbours of its vertex or edge there, all points off the facet
  /// where it holds none.
  Mask RidgeCandidates(const Mask& on, const Mask& ridge) const {
    Mask m;
    for (const Group& group : ctx_.groups) {
      const uint64_t gb = Extract(on, group.start, group.size);
      const uint64_t rb = Extract(ridge, group.start, group.size);
      const int c = PopCount(rb);
      uint64_t cb;
      if (rb == 0) {
        cb = group.full & ~gb;
      } else if (rb == group.full) {
        cb = 0;
      } else if (c == 1) {
        const int v = __builtin_ctzll(rb);
        cb = ((uint64_t{1} << group.Prev(v)) | (uint64_t{1} << group.Next(v))) & ~gb;
      } else if (c == 2) {
        const int i = __builtin_ctzll(rb), k = 63 - __builtin_clzll(rb);
        const int last = k == i + 1 ? k : i;
        cb = (uint64_t{1} << group.Next(last)) & ~gb;
      } else {
        cb = group.full & ~gb;
      }
      if (cb) m = m | Deposit(cb, group.start);
    }
    return m;
  }

  /// Marks the link into `id` across `ridge` as seen from this side; false when none.
  bool MatchPending(int id, const Mask& ridge) {
    for (int l = facets_[id].pending; l >= 0; l = links_[l].next) {
      if (!links_[l].matched && links_[l].ridge == ridge) {
        links_[l].matched = true;
        return true;
      }
    }
    return false;
  }

  /// Crosses a ridge of a join facet: its hyperplane from the frame, then the ratio test.
  /// which: 0 drops a vertex, 1 keeps an edge's a, 2 keeps its b, 3 keeps polygon edge j.
  bool CrossJoinRidge(int id, const Mask& ridge, const Frame& frame, const Feature& f, int feature,
                      int which, int j, const Mask& candidates) {
    const int sigma_row = frame.sigma_row[feature];
    const Vec6 sigma_grad = sigma_row >= 0 ? frame.dual[sigma_row] : frame.base_sigma_grad;
    const double sigma_c = sigma_row >= 0 ? 0.0 : 1.0;
    Vec6 grad;
    double c0;
    switch (which) {
      case 0:  // sigma >= 0
        grad = sigma_grad;
        c0 = sigma_c;
        break;
      case 1:  // z >= 0
        grad = frame.dual[frame.z_row[feature]];
        c0 = 0.0;
        break;
      case 2:  // sigma - z >= 0
        grad = sigma_grad - frame.dual[frame.z_row[feature]];
        c0 = sigma_c;
        break;
      default: {  // h sigma - e . z >= 0
        const Group& group = ctx_.groups[f.group];
        const Vec2& e = group.edge_normal[j];
        const double h = group.edge_offset[j];
        const int z = frame.z_row[feature];
        grad = h * sigma_grad - e(0) * frame.dual[z] - e(1) * frame.dual[z + 1];
        c0 = h * sigma_c;
        break;
      }
    }
    // the ridge hyperplane L = 0 of L(w) = c0 + grad . (w - origin), positive inside: the
    // outward normal -grad, not normalized
    const double g2 = grad.squaredNorm();
    if (!(g2 > 0.0)) return Fail("a ridge has no normal");
    const Vec6 b = -grad;
    const double beta_r = b.dot(ctx_.p[frame.origin]) + c0;
    return CrossRidge(id, ridge, b, beta_r, g2, candidates);
  }

  /// Rotates facet `id`'s hyperplane about its ridge (b . w = beta_r, b the outward normal
  /// within the facet, b2 = |b|^2) to the first of the candidate points: the neighbouring
  /// facet, found or added, and a link to it.
  bool CrossRidge(int id, const Mask& ridge, const Vec6& b, double beta_r, double b2,
                  const Mask& candidates) {
    ++stats_->pivots;
    const Vec6 a = facets_[id].normal;
    const double beta = facets_[id].offset;
    // the ratio test: largest y / -x, the first point the rotating hyperplane meets (every
    // candidate is below the facet: -x > tol)
    int list[kMaxPoints];
    double xs[kMaxPoints], ys[kMaxPoints];
    int count = 0, first = 0;
    double top = -std::numeric_limits<double>::infinity(), second = top;
    double shallowest = std::numeric_limits<double>::infinity();
    ForEach(candidates, [&](int p) {
      const double x = x_[p], y = b.dot(ctx_.p[p]) - beta_r, ratio = y / -x;
      first = ratio > top ? count : first;
      second = std::max(second, std::min(top, ratio));
      top = std::max(top, ratio);
      shallowest = std::min(shallowest, -x);
      list[count] = p;
      xs[count] = x;
      ys[count++] = y;
    });
    if (count == 0) return Fail("no point beyond a ridge");
    const int best = list[first];
    const double best_x = xs[first], best_y = ys[first];
    // |best_y a - best_x b| (a and b orthogonal)
    const double rho = std::sqrt(best_y * best_y + b2 * best_x * best_x);
    const double inverse = 1.0 / rho;
    const Vec6 normal = (best_y * inverse) * a - (best_x * inverse) * b;
    const double offset = (best_y * beta - best_x * beta_r) * inverse;
    Mask next;
    if (top_) {
      // ties, closed over each polygon: a hyperplane through two non-adjacent vertices or
      // three of a polygon contains it
      // (a candidate's distance from the new hyperplane is
      // -x (top - ratio) / sqrt(top^2 + b2), so none but the best is within the tolerance when
      // the runner-up trails by more than tol sqrt(top^2 + b2) / min(-x))
      Mask tied;
      tied.Set(best);
      if (top - second <= ctx_.tol * std::sqrt(top * top + b2) / shallowest) {
        const double limit = ctx_.tol * rho;
        for (int i = 0; i < count; ++i) {
          if (std::abs(best_y * xs[i] - best_x * ys[i]) <= limit) tied.Set(list[i]);
        }
      }
      next = ridge | tied;
      Mask rest = tied;
      while (!rest.Empty()) {
        const Group& group = ctx_.groups[ctx_.group_of[rest.First()]];
        rest = rest.AndNot(Deposit(group.full, group.start));
        const uint64_t bits = Extract(next, group.start, group.size);
        const int c = PopCount(bits);
        if (c <= 1 || c == group.size) continue;
        if (c == 2) {
          const int i = __builtin_ctzll(bits), k = 63 - __builtin_clzll(bits);
          if (k == i + 1 || (i == 0 && k == group.size - 1)) continue;
        }
        next = next | Deposit(group.full, group.start);
      }
    } else {
      next = OnSet(normal, offset);
      if (!next.Contains(ridge) || !next.Test(best)) return Fail("a ridge left its facet");
    }
    int target = table_.Find(next);
    if (target < 0) {
      if (static_cast<int>(facets_.size()) >= kMaxFacets) return Fail("too many facets");
      target = static_cast<int>(facets_.size());
      WalkFacet f;
      f.on = next;
      f.normal = normal;
      f.offset = offset;
      facets_.push_back(f);
      table_.Insert(next, target);
    } else if (facets_[target].processed) {
      return Fail("a ridge led into a finished facet");
    }
    Link link;
    link.from = id;
    link.to = target;
    link.ridge = ridge;
    link.next = facets_[target].pending;
    facets_[target].pending = static_cast<int>(links_.size());
    links_.push_back(link);
    return true;
  }

  const Context& ctx_;
  Stats* stats_;
  Mask subset_;
  int level_;
  Constraints c_;
  bool top_;
  WalkBuffers& buffers_;
  std::vector<int>& points_;
  std::vector<double>& x_;  ///< signed distance from the facet being processed, by point
  std::vector<WalkFacet>& facets_;
  std::vector<Link>& links_;
  FacetTable& table_;
  double volume_ = 0.0;
  const char* why_ = nullptr;
};

/// What a block of rows is: m equal rows (a frictionless contact), a strictly convex planar
/// polygon in cyclic order, or neither.
enum class BlockKind { kPoint, kPolygon, kInvalid };

BlockKind CheckBlock(const Eigen::Ref<const Wrenches>& w, int start, int m, double tol) {
  const Vec6 o = w.row(start).transpose();
  int far = start;
  double size = 0.0;
  for (int j = start; j < start + m; ++j) {
    const double d = (w.row(j).transpose() - o).norm();
    if (d > size) size = d, far = j;
  }
  if (size <= tol) return BlockKind::kPoint;
  if (m < 3) return BlockKind::kInvalid;
  // an orthonormal frame of the plane through the rows
  Vec6 basis[2];
  basis[0] = (w.row(far).transpose() - o) / size;
  double best = 0.0;
  for (int j = start; j < start + m; ++j) {
    const Vec6 r = Orthogonalize(w.row(j).transpose() - o, basis, 1);
    if (r.norm() > best) best = r.norm(), basis[1] = r / r.norm();
  }
  const double planar = kPolygonTolerance * size;
  if (best <= planar) return BlockKind::kInvalid;
  basis[1] = Orthogonalize(basis[1], basis, 1).normalized();
  std::vector<Vec2> u(m);
  for (int j = 0; j < m; ++j) {
    const Vec6 d = w.row(start + j).transpose() - o;
    if (Orthogonalize(d, basis, 2).norm() > planar) return BlockKind::kInvalid;
    u[j] = Vec2(basis[0].dot(d), basis[1].dot(d));
  }
  // strictly convex, turning one way, once around
  int sign = 0;
  double turning = 0.0;
  for (int j = 0; j < m; ++j) {
    const Vec2 da = u[(j + 1) % m] - u[j], db = u[(j + 2) % m] - u[(j + 1) % m];
    const double la = da.norm(), lb = db.norm();
    if (la <= planar || lb <= planar) return BlockKind::kInvalid;
    const double cross = da(0) * db(1) - da(1) * db(0);
    if (std::abs(cross) <= kMinTurn * la * lb) return BlockKind::kInvalid;
    const int s = cross > 0.0 ? 1 : -1;
    if (sign != 0 && s != sign) return BlockKind::kInvalid;
    sign = s;
    turning += std::atan2(cross, da.dot(db));
  }
  constexpr double kTwoPi = 6.283185307179586;
  if (std::abs(std::abs(turning) - kTwoPi) > 1e-6) return BlockKind::kInvalid;
  return BlockKind::kPolygon;
}

/// True when every block of m rows is a point or a polygon.
bool BlocksValid(const Eigen::Ref<const Wrenches>& w, int m, double tol) {
  if (m < 1 || w.rows() % m != 0) return false;
  for (int start = 0; start < w.rows(); start += m) {
    if (CheckBlock(w, start, m, tol) == BlockKind::kInvalid) return false;
  }
  return true;
}

/// Frame, frame coordinates, edges and area of a polygon group (size >= 3).
void BuildPolygon(const Context& ctx, Group* g) {
  g->frame[0] = g->start;
  g->frame[1] = g->start + g->size / 3;
  g->frame[2] = g->start + 2 * g->size / 3;
  const Vec6& q0 = ctx.p[g->frame[0]];
  const Vec6 u = ctx.p[g->frame[1]] - q0, v = ctx.p[g->frame[2]] - q0;
  Eigen::Matrix2d gram;
  gram << u.dot(u), u.dot(v), u.dot(v), v.dot(v);
  const Eigen::Matrix2d inverse = gram.inverse();
  g->z.resize(g->size);
  for (int j = 0; j < g->size; ++j) {
    const Vec6 d = ctx.p[g->start + j] - q0;
    g->z[j] = inverse * Vec2(u.dot(d), v.dot(d));
  }
  double twice_area = 0.0;
  for (int j = 0; j < g->size; ++j) {
    const Vec2& a = g->z[j];
    const Vec2& b = g->z[g->Next(j)];
    twice_area += a(0) * b(1) - a(1) * b(0);
  }
  g->area = 0.5 * std::abs(twice_area);
  const double orientation = twice_area > 0.0 ? 1.0 : -1.0;
  g->edge_normal.resize(g->size);
  g->edge_offset.resize(g->size);
  for (int j = 0; j < g->size; ++j) {
    const Vec2 d = g->z[g->Next(j)] - g->z[j];
    g->edge_normal[j] = orientation * Vec2(d(1), -d(0));
    g->edge_offset[j] = g->edge_normal[j].dot(g->z[j]);
  }
}

/// The hull of the context's points.
StructuredHull Walk(const Context& ctx) {
  StructuredHull hull;
  Stats stats;
  Cache().Reset();
  Walker walker(ctx, &stats, ctx.all, kDim, Constraints(), /*top=*/true);
  const bool ok = walker.Run();
  hull.num_pivots = stats.pivots;
  hull.num_dependent_facets = stats.dependent;
  if (!ok) {
    hull.status = StructuredHullStatus::kUncertified;
    hull.message = walker.why();
    return hull;
  }
  const std::vector<WalkFacet>& facets = walker.facets();
  const int h = static_cast<int>(facets.size());
  hull.normals.resize(h, kDim);
  hull.offsets.resize(h);
  for (int k = 0; k < h; ++k) {
    hull.normals.row(k) = facets[k].normal.transpose();
    hull.offsets(k) = facets[k].offset;
  }
  hull.neighbors.assign(h, {});
  std::vector<int> degree(h, 0);
  for (const Link& link : walker.links()) ++degree[link.from], ++degree[link.to];
  for (int k = 0; k < h; ++k) hull.neighbors[k].reserve(degree[k]);
  for (const Link& link : walker.links()) {
    hull.neighbors[link.from].push_back(link.to);
    hull.neighbors[link.to].push_back(link.from);
  }
  for (auto& list : hull.neighbors) {
    std::sort(list.begin(), list.end());
    if (std::adjacent_find(list.begin(), list.end()) != list.end()) {
      hull = StructuredHull();
      hull.status = StructuredHullStatus::kUncertified;
      hull.message = "two facets share two ridges";
      return hull;
    }
  }
  hull.num_ridges = static_cast<int>(walker.links().size());
  hull.volume = ctx.volume ? walker.volume() : 0.0;
  hull.status = StructuredHullStatus::kOk;
  return hull;
}

}  // namespace

StructuredHull ComputeStructuredHull(const Eigen::Ref<const Wrenches>& points,
                                     const StructuredHullParams& params) {
  StructuredHull hull;
  const auto not_applicable = [&hull](const std::string& why) {
    hull.status = StructuredHullStatus::kNotApplicable;
    hull.message = why;
    return hull;
  };
  const int n = static_cast<int>(points.rows());
  if (n < kMinPoints) return not_applicable("fewer than 7 points");
  if (n > kMaxPoints) return not_applicable("more than 128 points");
  if (!points.allFinite()) return not_applicable("points are not finite");
  if (!std::isfinite(params.merge_tolerance) || params.merge_tolerance < 0.0) {
    return not_applicable("merge_tolerance must be finite and >= 0");
  }
  try {
    Context ctx;
    const double scale = std::max(1.0, points.cwiseAbs().maxCoeff());
    ctx.tol = kOnTolerance * scale;
    ctx.rank_tol = kRankTolerance * scale;
    ctx.condition_tol = kConditionTolerance * scale;
    ctx.normal_gap = kMergeMargin * params.merge_tolerance;
    ctx.volume = params.compute_volume;
    // the contact polygons: given or detected block size
    int m = 0;
    if (params.edges_per_contact > 0) {
      if (params.edges_per_contact >= 3 && params.edges_per_contact <= kMaxPolygon &&
          BlocksValid(points, params.edges_per_contact, ctx.tol)) {
        m = params.edges_per_contact;
      }
    } else {
      for (int size = std::min(n, kMaxPolygon); size >= 3 && m == 0; --size) {
        if (n % size == 0 && BlocksValid(points, size, ctx.tol)) m = size;
      }
    }
    if (m == 0 && !params.allow_unstructured) {
      return not_applicable("the rows are not blocks of contact polygons");
    }
    const int block = m > 0 ? m : 1;
    // unique points, block by block in row order; a block's new points form its group
    for (int start = 0; start < n; start += block) {
      Group group;
      group.start = static_cast<int>(ctx.p.size());
      for (int j = start; j < start + block; ++j) {
        const Vec6 w = points.row(j).transpose();
        bool seen = false;
        for (const Vec6& q : ctx.p) {
          if ((q - w).cwiseAbs().maxCoeff() <= ctx.tol) {
            seen = true;
            break;
          }
        }
        if (seen) continue;
        ctx.group_of.push_back(static_cast<int>(ctx.groups.size()));
        ctx.all.Set(static_cast<int>(ctx.p.size()));
        ctx.p.push_back(w);
      }
      group.size = static_cast<int>(ctx.p.size()) - group.start;
      if (group.size == 0) continue;
      group.full = group.size == 64 ? ~uint64_t{0} : (uint64_t{1} << group.size) - 1;
      ctx.groups.push_back(group);
    }
    ctx.n = static_cast<int>(ctx.p.size());
    if (ctx.n < kMinPoints) return not_applicable("fewer than 7 distinct points");
    ctx.stride = (ctx.n + 3) & ~3;
    ctx.soa.assign(static_cast<size_t>(kDim) * ctx.stride, 0.0);
    for (int i = 0; i < ctx.n; ++i) {
      for (int d = 0; d < kDim; ++d) ctx.soa[d * ctx.stride + i] = ctx.p[i](d);
    }
    for (Group& group : ctx.groups) {
      if (group.size >= 3) BuildPolygon(ctx, &group);
    }
    hull = Walk(ctx);
    hull.edges_per_contact = m;
    return hull;
  } catch (const std::bad_alloc&) {
    hull = StructuredHull();
    hull.status = StructuredHullStatus::kUncertified;
    hull.message = "out of memory";
    return hull;
  }
}

}  // namespace grasp::evaluator
