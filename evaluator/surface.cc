#include "evaluator/surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <Eigen/Geometry>

#include "common/assert.h"

namespace grasp::evaluator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Sorts `order` (and `keys` alongside) ascending by the 32-bit keys: LSD radix sort with
/// four 8-bit passes, linear in the count (paper section IV-B).
void RadixSort(std::vector<unsigned>& keys, std::vector<int>& order,
               std::vector<unsigned>& tmp_keys, std::vector<int>& tmp_order) {
  const size_t n = keys.size();
  tmp_keys.resize(n);
  tmp_order.resize(n);
  for (int shift = 0; shift < 32; shift += 8) {
    size_t count[257] = {};
    for (size_t i = 0; i < n; ++i) ++count[((keys[i] >> shift) & 0xff) + 1];
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (size_t i = 0; i < n; ++i) {
      const size_t dst = count[(keys[i] >> shift) & 0xff]++;
      tmp_keys[dst] = keys[i];
      tmp_order[dst] = order[i];
    }
    keys.swap(tmp_keys);
    order.swap(tmp_order);
  }
}

/// The bit pattern of the largest float not above the positive double `x`: for positive
/// floats the IEEE-754 patterns order like the values, so radix-sorting them sorts the bounds.
unsigned FloorFloatBits(double x, float* rounded) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  *rounded = f;
  unsigned bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

/// Reference: every eligible point, every hyperplane.
void SurfaceNaive(const Hyperplanes& planes, const DisturbanceSet& set,
                  const Eigen::Ref<const Points3>& directions, Surface* surface) {
  const int num_planes = planes.size();
  const double* a_f = planes.a_f.data();
  const double* a_tau = planes.a_tau.data();
  const double* beta = planes.beta.data();
  for (int d = 0; d < directions.rows(); ++d) {
    const Eigen::Vector3d u = directions.row(d).transpose();
    double best = kInf;
    int worst = -1;
    for (int i = 0; i < set.size(); ++i) {
      if (!set.Eligible(i, u)) continue;
      if (worst < 0) worst = i;
      const Eigen::Vector3d pxu = set.p_RV.row(i).transpose().cross(u);
      for (int k = 0; k < num_planes; ++k) {
        const double* af = a_f + 3 * k;
        const double* at = a_tau + 3 * k;
        const double denominator = -(af[0] * u.x() + af[1] * u.y() + af[2] * u.z() +
                                     at[0] * pxu.x() + at[1] * pxu.y() + at[2] * pxu.z());
        if (denominator > 0.0 && beta[k] < best * denominator) {
          best = beta[k] / denominator;
          worst = i;
        }
      }
    }
    surface->radius(d) = best;
    surface->worst_point[d] = worst;
  }
}

/// Algorithm 1 of the paper: N hyperplane orderings by the bucket lower bounds (eq. 13),
/// points in decreasing torque arm, break once the running minimum is below the bound.
void SurfacePaper(const Hyperplanes& planes, const DisturbanceSet& set,
                  const Eigen::Ref<const Points3>& directions, int buckets, SurfaceWorkspace& ws,
                  Surface* surface) {
  if (buckets <= 0 || set.r_max <= 0.0) {
    SurfaceNaive(planes, set, directions, surface);  // N = 0: no sorting, no early break
    return;
  }
  const int num_planes = planes.size();
  const double r_max = set.r_max;
  const int num_buckets = buckets;

  // bucket b holds torque arms up to (b + 1) r_max / N; its hyperplanes are stored in
  // increasing order of their lower bound there, rounded down to float for the radix sort
  ws.sorted.resize(static_cast<size_t>(num_buckets) * num_planes);
  ws.keys.resize(num_planes);
  ws.order.resize(num_planes);
  std::vector<float> rounded(num_planes);
  std::vector<double> force_norm(num_planes), torque_norm(num_planes);
  for (int k = 0; k < num_planes; ++k) {
    force_norm[k] = planes.a_f.row(k).norm();
    torque_norm[k] = planes.a_tau.row(k).norm();
  }
  for (int b = 0; b < num_buckets; ++b) {
    const double arm = (b + 1) * r_max / num_buckets;
    for (int k = 0; k < num_planes; ++k) {
      const double denominator = force_norm[k] + arm * torque_norm[k];
      ws.keys[k] = FloorFloatBits(planes.beta(k) / denominator, &rounded[k]);
      ws.order[k] = k;
    }
    RadixSort(ws.keys, ws.order, ws.tmp_keys, ws.tmp_order);
    SurfaceWorkspace::SortedPlane* out = ws.sorted.data() + static_cast<size_t>(b) * num_planes;
    for (int j = 0; j < num_planes; ++j) {
      const int k = ws.order[j];
      for (int c = 0; c < 3; ++c) {
        out[j].a_f[c] = planes.a_f(k, c);
        out[j].a_tau[c] = planes.a_tau(k, c);
      }
      out[j].beta = planes.beta(k);
      out[j].bound = rounded[k];
    }
  }

  for (int d = 0; d < directions.rows(); ++d) {
    const Eigen::Vector3d u = directions.row(d).transpose();

    // eligible points, decreasing in |p x u|
    ws.by_arm.clear();
    for (int i = 0; i < set.size(); ++i) {
      if (set.Eligible(i, u))
        ws.by_arm.push_back({-set.p_RV.row(i).transpose().cross(u).norm(), i});
    }
    std::sort(ws.by_arm.begin(), ws.by_arm.end());

    double best = kInf;
    int worst = ws.by_arm.empty() ? -1 : ws.by_arm.front().second;
    for (const auto& [negative_arm, i] : ws.by_arm) {
      const Eigen::Vector3d pxu = set.p_RV.row(i).transpose().cross(u);
      const int b =
          std::min(num_buckets - 1, static_cast<int>(-negative_arm * num_buckets / r_max));
      const SurfaceWorkspace::SortedPlane* plane =
          ws.sorted.data() + static_cast<size_t>(b) * num_planes;
      const SurfaceWorkspace::SortedPlane* const end = plane + num_planes;
      for (; plane != end && !(best < plane->bound); ++plane) {
        const double denominator =
            -(plane->a_f[0] * u.x() + plane->a_f[1] * u.y() + plane->a_f[2] * u.z() +
              plane->a_tau[0] * pxu.x() + plane->a_tau[1] * pxu.y() + plane->a_tau[2] * pxu.z());
        if (denominator > 0.0 && plane->beta < best * denominator) {
          best = plane->beta / denominator;
          worst = i;
        }
      }
    }
    surface->radius(d) = best;
    surface->worst_point[d] = worst;
  }
}

/// Steepest-ascent walk on a convex polytope's vertex graph: returns the position (into
/// `rows`) maximising rows(pos) . v, starting from `start`. A vertex no neighbour improves is
/// a global maximum of a linear function on a convex polytope.
int ClimbHull(const Points3& points, const std::vector<int>& rows,
              const std::vector<std::vector<int>>& neighbors, const Eigen::Vector3d& v, int start,
              double* value) {
  int current = start;
  double best = points.row(rows[current]).dot(v);
  for (;;) {
    int next = -1;
    for (int nb : neighbors[current]) {
      const double value_nb = points.row(rows[nb]).dot(v);
      if (value_nb > best) {
        best = value_nb;
        next = nb;
      }
    }
    if (next < 0) break;
    current = next;
  }
  *value = best;
  return current;
}

/// max over every point of h_p(u), as max_k [u . c_k + h_V(t_k x u)] with h_V the support
/// function of the hull points, each walked from the hyperplane's last maximiser
/// (ws.warm). *plane is tried first (the previous direction's maximiser) and updated;
/// hyperplanes whose bound u . c_k + |t_k x u| r_max cannot beat the running maximum are
/// skipped. *row receives the maximising point.
double SupportOverAllPoints(const Hyperplanes& planes, const DisturbanceSet& set,
                            const Eigen::Vector3d& u, SurfaceWorkspace& ws, int* plane, int* row) {
  const bool climb = !set.hull_neighbors.empty();
  const int num_planes = planes.size();
  double h = -kInf;
  auto visit = [&](int k) {
    const Eigen::Vector3d v = planes.t.row(k).transpose().cross(u);
    const double uc = planes.c.row(k).dot(u);
    if (uc + v.norm() * set.r_max <= h) return;
    double support = -kInf;
    int position = 0;
    if (climb) {
      position = ClimbHull(set.p_RV, set.hull, set.hull_neighbors, v, ws.warm[k], &support);
      ws.warm[k] = position;
    } else {
      for (int j = 0; j < static_cast<int>(set.hull.size()); ++j) {
        const double value = set.p_RV.row(set.hull[j]).dot(v);
        if (value > support) {
          support = value;
          position = j;
        }
      }
    }
    if (uc + support > h) {
      h = uc + support;
      *plane = k;
      *row = set.hull[position];
    }
  };
  const int first = *plane;
  visit(first);
  for (int k = 0; k < num_planes; ++k) {
    if (k != first) visit(k);
  }
  return h;
}

/// Fast form with every point eligible (math note 3.2): only the hull points matter.
void SurfaceFastUnrestricted(const Hyperplanes& planes, const DisturbanceSet& set,
                             const Eigen::Ref<const Points3>& directions, SurfaceWorkspace& ws,
                             Surface* surface) {
  ws.warm.assign(planes.size(), 0);
  int plane = 0;
  for (int d = 0; d < directions.rows(); ++d) {
    int worst = -1;
    const double h =
        SupportOverAllPoints(planes, set, directions.row(d).transpose(), ws, &plane, &worst);
    surface->radius(d) = h > 0.0 ? 1.0 / h : kInf;
    surface->worst_point[d] = worst;
  }
}

/// h_p(u) = max_k [c_k . u + t_k . w] with w = u x p and q = rows [c_k, t_k], walked on the
/// hyperplanes' dual graph from *warm (a full scan when *warm < 0); *warm receives the maximiser.
inline double WalkPointSupport(const std::vector<std::vector<int>>& neighbors, const double* q,
                               int num_planes, const Eigen::Vector3d& u, const Eigen::Vector3d& w,
                               int* warm) {
  const double ux = u.x(), uy = u.y(), uz = u.z(), wx = w.x(), wy = w.y(), wz = w.z();
  auto objective = [&](int k) {
    const double* qk = q + 6 * k;
    return qk[0] * ux + qk[1] * uy + qk[2] * uz + qk[3] * wx + qk[4] * wy + qk[5] * wz;
  };
  int current = *warm;
  double best;
  if (current < 0) {
    current = 0;
    best = objective(0);
    for (int k = 1; k < num_planes; ++k) {
      const double value = objective(k);
      if (value > best) {
        best = value;
        current = k;
      }
    }
  } else {
    best = objective(current);
    for (;;) {
      int next = -1;
      for (int nb : neighbors[current]) {
        const double value = objective(nb);
        if (value > best) {
          best = value;
          next = nb;
        }
      }
      if (next < 0) break;
      current = next;
    }
  }
  *warm = current;
  return best;
}

/// The rows [c_k, t_k] of the hyperplanes in ws.q, so that the walk's objective is one 6-D dot
/// product.
const double* WalkRows(const Hyperplanes& planes, SurfaceWorkspace& ws) {
  ws.q.resize(6 * static_cast<size_t>(planes.size()));
  for (int k = 0; k < planes.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      ws.q[6 * k + j] = planes.c(k, j);
      ws.q[6 * k + 3 + j] = planes.t(k, j);
    }
  }
  return ws.q.data();
}

/// Sets with more points than this visit their eligible points by torque arm with a bound.
constexpr int kLargeSet = 64;
/// Torque-arm buckets of large sets.
constexpr int kArmBuckets = 32;

/// The torque-arm bucket of row i for u, |u x p| / r_max in kArmBuckets equal steps.
int ArmBucket(const DisturbanceSet& set, const Eigen::Vector3d& u, int i) {
  const double arm = u.cross(set.p_RV.row(i).transpose()).norm();
  return std::min(kArmBuckets - 1, static_cast<int>(arm / set.r_max * kArmBuckets));
}

/// The points of `set` eligible for u in the large-set visiting order: by torque-arm bucket
/// (|u x p| / r_max in 32 equal steps), longest first, by row within a bucket. Appends them to
/// *points and the end of each bucket (in that order, relative to the start) to ends[0 ..
/// kArmBuckets). `bucket_of` is scratch.
void OrderEligible(const DisturbanceSet& set, const Eigen::Vector3d& u, std::vector<int>* points,
                   int* ends, std::vector<int>* bucket_of) {
  int count[kArmBuckets] = {};
  bucket_of->clear();
  const size_t first = points->size();
  for (int i = 0; i < set.size(); ++i) {
    if (!set.Eligible(i, u)) continue;
    const int b = ArmBucket(set, u, i);
    points->push_back(i);
    bucket_of->push_back(b);
    ++count[b];
  }
  // position j holds bucket kArmBuckets - 1 - j
  int fill[kArmBuckets];
  int end = 0;
  for (int j = 0; j < kArmBuckets; ++j) {
    fill[j] = end;
    end += count[kArmBuckets - 1 - j];
    ends[j] = end;
  }
  std::vector<int> ordered(points->size() - first);
  for (size_t k = 0; k < ordered.size(); ++k) {
    ordered[fill[kArmBuckets - 1 - (*bucket_of)[k]]++] = (*points)[first + k];
  }
  std::copy(ordered.begin(), ordered.end(), points->begin() + static_cast<std::ptrdiff_t>(first));
}

/// Fast form with cones: per eligible point, h_p(u) = max_k [u . c_k + t_k . (u x p)], a
/// linear function of the polar vertices (a_k / beta_k), walked on the hyperplanes' dual graph
/// (the polar polytope's edges) from the point's last maximiser. Large sets visit eligible
/// points in buckets of decreasing arm |u x p| (OrderEligible, or `cache` when given) and stop
/// once max_k (u . c_k + |t_k x u| arm) cannot beat the running maximum.
void SurfaceFastCones(const Hyperplanes& planes, const DisturbanceSet& set,
                      const Eigen::Ref<const Points3>& directions, SurfaceWorkspace& ws,
                      const DirectionCache* cache, Surface* surface) {
  const int num_planes = planes.size();
  const bool large = set.size() > kLargeSet && set.r_max > 0.0;
  const double* q = WalkRows(planes, ws);
  ws.point_warm.assign(set.size(), -1);
  ws.uc.resize(num_planes);
  double* uc = ws.uc.data();
  std::vector<double> t_across(num_planes);

  int scan_ends[kArmBuckets];
  std::vector<int> bucket_of;
  for (int d = 0; d < directions.rows(); ++d) {
    const Eigen::Vector3d u = directions.row(d).transpose();
    double h = -kInf;
    int worst = -1;
    auto visit = [&](int i) {
      const Eigen::Vector3d w = u.cross(set.p_RV.row(i).transpose());
      const double value =
          WalkPointSupport(planes.neighbors, q, num_planes, u, w, &ws.point_warm[i]);
      if (worst < 0 || value > h) {
        h = value;
        worst = i;
      }
    };
    if (!large) {
      for (int i = 0; i < set.size(); ++i) {
        if (set.Eligible(i, u)) visit(i);
      }
    } else {
      // the bound's terms: u . c_k, and |t_k x u| since u x p is normal to u
      for (int k = 0; k < num_planes; ++k) {
        uc[k] = planes.c.row(k).dot(u);
        t_across[k] = planes.t.row(k).transpose().cross(u).norm();
      }
      const int* order;
      const int* ends;
      if (cache != nullptr) {
        order = cache->points.data() + cache->offsets[d];
        ends = cache->bucket_ends.data() + static_cast<size_t>(d) * kArmBuckets;
      } else {
        ws.points.clear();
        OrderEligible(set, u, &ws.points, scan_ends, &bucket_of);
        order = ws.points.data();
        ends = scan_ends;
      }
      // longest arms first; stop when no point of the bucket can beat h
      for (int j = 0; j < kArmBuckets; ++j) {
        const int begin = j == 0 ? 0 : ends[j - 1];
        if (begin == ends[j]) continue;
        if (worst >= 0) {
          const double arm = (kArmBuckets - j) * set.r_max / kArmBuckets;
          double bound = -kInf;
          for (int k = 0; k < num_planes; ++k) bound = std::max(bound, uc[k] + t_across[k] * arm);
          if (bound <= h) break;
        }
        for (int m = begin; m < ends[j]; ++m) visit(order[m]);
      }
    }
    surface->radius(d) = worst < 0 ? kInf : (h > 0.0 ? 1.0 / h : kInf);
    surface->worst_point[d] = worst;
  }
}

/// Fast form with cones on large sets: per direction, branch and bound over the set's ball
/// tree. A node of centre q and radius rho bounds h_p(u) over its points by
/// max_k [u . c_k + t_k . (u x q)] + rho max_k |t_k x u| (the first term walked on the dual
/// graph from the node's last maximiser, as a point's) and is skipped when that is below the
/// best so far, or when no cone axis of its points comes within atan(mu_d) of u. Ties go to
/// the point SurfaceFastCones would visit first (longer arm bucket, then lower row).
void SurfaceTreeCones(const Hyperplanes& planes, const DisturbanceSet& set,
                      const Eigen::Ref<const Points3>& directions, SurfaceWorkspace& ws,
                      Surface* surface) {
  const PointTree& tree = set.tree;
  const int num_planes = planes.size();
  const double* q = WalkRows(planes, ws);
  ws.point_warm.assign(set.size(), -1);
  ws.node_warm.assign(tree.nodes.size(), -1);
  // a node holds no point eligible for u when its cone axis is farther than its spread plus
  // atan(mu_d) from u: u . axis below the cosine of that angle (-2: never; a margin of 1e-9
  // rad, and acos below 0.01 rad, where the cosine is too flat to compare)
  std::vector<double> cos_reach;
  if (tree.cone_spread.size() == tree.nodes.size()) {
    cos_reach.resize(tree.nodes.size());
    for (size_t n = 0; n < tree.nodes.size(); ++n) {
      const double reach = tree.cone_spread[n] + set.half_angle + 1e-9;
      cos_reach[n] = tree.cone_spread[n] < M_PI && reach < M_PI ? std::cos(reach) : -2.0;
    }
  }
  ws.t_squared.resize(num_planes);
  for (int k = 0; k < num_planes; ++k) ws.t_squared[k] = planes.t.row(k).squaredNorm();
  struct Pending {
    int node;
    double bound;
  };
  std::vector<Pending> stack;
  for (int d = 0; d < directions.rows(); ++d) {
    const Eigen::Vector3d u = directions.row(d).transpose();
    // max_k |t_k x u| = sqrt(max_k |t_k|^2 - (t_k . u)^2), u a unit vector
    double across_squared = 0.0;
    for (int k = 0; k < num_planes; ++k) {
      const double along = q[6 * k + 3] * u.x() + q[6 * k + 4] * u.y() + q[6 * k + 5] * u.z();
      across_squared = std::max(across_squared, ws.t_squared[k] - along * along);
    }
    const double t_across = std::sqrt(across_squared);
    const auto node_bound = [&](int n) {
      const PointTree::Node& node = tree.nodes[n];
      if (!cos_reach.empty() && cos_reach[n] > -2.0) {
        const double cosine = tree.cone_axis[n].dot(u);
        const double reach = tree.cone_spread[n] + set.half_angle + 1e-9;
        const bool none = reach >= 0.01
                              ? cosine < cos_reach[n]
                              : std::acos(std::clamp(cosine, -1.0, 1.0)) > reach;
        if (none) return -kInf;
      }
      const double value = WalkPointSupport(planes.neighbors, q, num_planes, u,
                                            u.cross(node.center), &ws.node_warm[n]);
      const double reach = node.radius * t_across;
      return value + reach + 1e-12 * (std::abs(value) + reach);
    };
    double h = -kInf;
    int worst = -1, worst_bucket = -1;
    stack.clear();
    if (!tree.nodes.empty()) {
      const double root = node_bound(0);
      if (root > -kInf) stack.push_back({0, root});
    }
    while (!stack.empty()) {
      const Pending top = stack.back();
      stack.pop_back();
      if (worst >= 0 && top.bound < h) continue;
      const PointTree::Node& node = tree.nodes[top.node];
      if (node.left < 0) {
        for (int m = node.begin; m < node.end; ++m) {
          const int i = set.by_distance[tree.items[m]];
          if (!set.Eligible(i, u)) continue;
          const double value = WalkPointSupport(planes.neighbors, q, num_planes, u,
                                                u.cross(set.p_RV.row(i).transpose()),
                                                &ws.point_warm[i]);
          if (worst >= 0 && value < h) continue;
          const int bucket = ArmBucket(set, u, i);
          if (worst < 0 || value > h || bucket > worst_bucket ||
              (bucket == worst_bucket && i < worst)) {
            h = value;
            worst = i;
            worst_bucket = bucket;
          }
        }
        continue;
      }
      // the more promising child on top of the stack
      const double left = node_bound(node.left), right = node_bound(node.right);
      const bool left_first = left >= right;
      for (const int child : left_first ? std::array<int, 2>{node.right, node.left}
                                        : std::array<int, 2>{node.left, node.right}) {
        const double bound = child == node.left ? left : right;
        if (bound > -kInf && (worst < 0 || bound >= h)) stack.push_back({child, bound});
      }
    }
    surface->radius(d) = worst < 0 ? kInf : (h > 0.0 ? 1.0 / h : kInf);
    surface->worst_point[d] = worst;
  }
}

}  // namespace

Hyperplanes ShiftHyperplanes(const WrenchHull& hull, const Vector6d& w_RO) {
  const int num_planes = hull.num_hyperplanes();
  Hyperplanes planes;
  planes.a_f = hull.normals.leftCols<3>();
  planes.a_tau = hull.torque_scale * hull.normals.rightCols<3>();
  planes.beta = hull.offsets;
  planes.c.resize(num_planes, 3);
  planes.t.resize(num_planes, 3);
  for (int k = 0; k < num_planes; ++k) {
    planes.beta(k) +=
        planes.a_f.row(k).dot(w_RO.head<3>()) + planes.a_tau.row(k).dot(w_RO.tail<3>());
    planes.c.row(k) = -planes.a_f.row(k) / planes.beta(k);
    planes.t.row(k) = planes.a_tau.row(k) / planes.beta(k);
  }
  planes.neighbors = hull.neighbors;
  return planes;
}

bool Surface::closed() const {
  return std::all_of(worst_point.begin(), worst_point.end(), [](int i) { return i >= 0; });
}

double ComputeLambda(const Hyperplanes& planes, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& p_RV) {
  const Eigen::Vector3d pxu = p_RV.cross(u);
  double best = kInf;
  for (int k = 0; k < planes.size(); ++k) {
    const double denominator = -(planes.a_f.row(k).dot(u) + planes.a_tau.row(k).dot(pxu));
    if (denominator > 0.0) best = std::min(best, planes.beta(k) / denominator);
  }
  return best;
}

bool SurfaceUsesTree(const DisturbanceSet& set, const SurfaceParams& params) {
  return params.algorithm == SurfaceAlgorithm::kFast && !set.unrestricted &&
         set.size() >= params.tree_min_points && !set.tree.empty() &&
         set.tree.items.size() == static_cast<size_t>(set.size()) && set.r_max > 0.0;
}

DirectionCache BuildDirectionCache(const DisturbanceSet& set,
                                   const Eigen::Ref<const Points3>& directions, long max_entries) {
  DirectionCache cache;
  if (set.unrestricted || set.size() <= kLargeSet || !(set.r_max > 0.0)) return cache;
  cache.directions = directions;
  cache.num_points = set.size();
  cache.offsets.assign(1, 0);
  cache.bucket_ends.resize(static_cast<size_t>(directions.rows()) * kArmBuckets);
  std::vector<int> bucket_of;
  for (int d = 0; d < directions.rows(); ++d) {
    OrderEligible(set, directions.row(d).transpose(), &cache.points,
                  cache.bucket_ends.data() + static_cast<size_t>(d) * kArmBuckets, &bucket_of);
    if (static_cast<long>(cache.points.size()) > max_entries) return DirectionCache{};
    cache.offsets.push_back(static_cast<int>(cache.points.size()));
  }
  return cache;
}

DirectionCache BuildProbeCache(const DisturbanceSet& set,
                               const Eigen::Ref<const Points3>& directions, int around) {
  DirectionCache cache;
  if (set.unrestricted || set.size() <= kLargeSet || !(set.r_max > 0.0) || around < 1) {
    return cache;
  }
  cache.directions = directions;
  cache.num_points = set.size();
  cache.offsets.assign(1, 0);
  cache.bucket_ends.resize(static_cast<size_t>(directions.rows()) * kArmBuckets);
  for (int d = 0; d < directions.rows(); ++d) {
    const Eigen::Vector3d u = directions.row(d).transpose();
    const std::vector<int> best = ExtremeEligiblePoints(set, u, around);
    // in the fast algorithm's order: by arm bucket, longest first, by row within a bucket
    std::vector<std::pair<int, int>> by_bucket;  // (kArmBuckets - 1 - bucket, row)
    for (std::size_t j = 0; j < best.size(); ++j) {
      const int b = ArmBucket(set, u, best[j]);
      by_bucket.emplace_back(kArmBuckets - 1 - b, best[j]);
    }
    std::sort(by_bucket.begin(), by_bucket.end());
    int* ends = cache.bucket_ends.data() + static_cast<size_t>(d) * kArmBuckets;
    std::size_t next = 0;
    for (int j = 0; j < kArmBuckets; ++j) {
      while (next < by_bucket.size() && by_bucket[next].first == j) {
        cache.points.push_back(by_bucket[next++].second);
      }
      ends[j] = static_cast<int>(cache.points.size()) - cache.offsets.back();
    }
    cache.offsets.push_back(static_cast<int>(cache.points.size()));
  }
  return cache;
}

Surface ComputeSurface(const Hyperplanes& planes, const DisturbanceSet& set,
                       const Eigen::Ref<const Points3>& directions, const SurfaceParams& params,
                       SurfaceWorkspace& workspace, const DirectionCache* cache) {
  if (cache != nullptr && cache->empty()) cache = nullptr;
  if (cache != nullptr &&
      (cache->num_points != set.size() || cache->directions.rows() != directions.rows() ||
       cache->directions != directions)) {
    throw std::invalid_argument(
        "ComputeSurface: the direction cache was built for other directions or another set");
  }
  GRASP_ASSERT(set.size() > 0);
  GRASP_ASSERT(planes.size() == 0 || planes.beta.minCoeff() > 0.0);
  Surface surface;
  surface.radius.setConstant(directions.rows(), kInf);
  surface.worst_point.assign(directions.rows(), -1);
  switch (params.algorithm) {
    case SurfaceAlgorithm::kNaive:
      SurfaceNaive(planes, set, directions, &surface);
      break;
    case SurfaceAlgorithm::kPaper:
      SurfacePaper(planes, set, directions, params.buckets, workspace, &surface);
      break;
    case SurfaceAlgorithm::kFast:
      if (set.unrestricted) {
        SurfaceFastUnrestricted(planes, set, directions, workspace, &surface);
      } else {
        if (cache == nullptr && SurfaceUsesTree(set, params)) {
          SurfaceTreeCones(planes, set, directions, workspace, &surface);
        } else {
          SurfaceFastCones(planes, set, directions, workspace, cache, &surface);
        }
      }
      break;
  }
  return surface;
}

const char* ToString(SurfaceAlgorithm algorithm) {
  switch (algorithm) {
    case SurfaceAlgorithm::kNaive:
      return "naive";
    case SurfaceAlgorithm::kPaper:
      return "paper";
    case SurfaceAlgorithm::kFast:
      return "fast";
  }
  return "unknown";
}

}  // namespace grasp::evaluator
