#include "evaluator/exact_scores.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>

#include "common/assert.h"
#include "geometry/convex_hull.h"

namespace grasp::evaluator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Positions (into `xy`) of the 2-D convex hull vertices, strict (collinear points dropped):
/// Andrew's monotone chain.
std::vector<int> ConvexHull2d(const std::vector<Eigen::Vector2d>& xy) {
  const int n = static_cast<int>(xy.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return xy[a].x() < xy[b].x() || (xy[a].x() == xy[b].x() && xy[a].y() < xy[b].y());
  });
  if (n < 3) return order;
  auto cross = [&](int o, int a, int b) {
    return (xy[a] - xy[o]).x() * (xy[b] - xy[o]).y() - (xy[a] - xy[o]).y() * (xy[b] - xy[o]).x();
  };
  std::vector<int> chain(2 * n);
  int size = 0;
  for (int i = 0; i < n; ++i) {
    while (size >= 2 && cross(chain[size - 2], chain[size - 1], order[i]) <= 0) --size;
    chain[size++] = order[i];
  }
  for (int i = n - 2, lower = size + 1; i >= 0; --i) {
    while (size >= lower && cross(chain[size - 2], chain[size - 1], order[i]) <= 0) --size;
    chain[size++] = order[i];
  }
  chain.resize(std::max(1, size - 1));
  return chain;
}

}  // namespace

namespace {

/// Relative slack on the pruning bounds: they hold up to rounding.
constexpr double kSlack = 1.0 + 1e-12;

/// The exact minimum's search (math note 3.1): the largest max over u of u . g_k(p) over the
/// visited points, planes and cone axes. The points are visited in a fixed order (`order`:
/// the hull when unrestricted, else by decreasing |p|); ties go to the earliest (position,
/// plane, axis), so every visiting strategy gives the same result.
class ExactMinSearch {
 public:
  ExactMinSearch(const Hyperplanes& planes, const DisturbanceSet& set,
                 const std::vector<int>& order)
      : planes_(planes), set_(set), order_(order) {
    const int num_planes = planes.size();
    c_norm_.resize(num_planes);
    t_norm_.resize(num_planes);
    for (int k = 0; k < num_planes; ++k) {
      c_norm_[k] = planes.c.row(k).norm();
      t_norm_[k] = planes.t.row(k).norm();
    }
    cos_alpha_ = std::cos(set.half_angle);
    sin_alpha_ = std::sin(set.half_angle);
  }

  /// Every point in order, skipping planes (and, with cones, the remaining points) that
  /// cannot beat the best so far.
  void ScanInOrder() {
    const int num_planes = planes_.size();
    std::vector<int> all(num_planes);
    std::iota(all.begin(), all.end(), 0);
    // with cones: the bound over the remaining points at distances rounded up to kBoundSteps
    // levels of r_max
    constexpr int kBoundSteps = 64;
    const double r_scale = set_.r_max > 0.0 ? set_.r_max : 1.0;
    int bound_level = -1;
    double bound = kInf;
    for (int position = 0; position < static_cast<int>(order_.size()); ++position) {
      const int row = order_[position];
      if (!set_.unrestricted) {
        const double distance = set_.p_RV.row(row).norm();
        const int level =
            std::min(kBoundSteps, static_cast<int>(distance / r_scale * kBoundSteps) + 1);
        if (level != bound_level) {
          const double level_distance = level * r_scale / kBoundSteps;
          bound = 0.0;
          for (int k = 0; k < num_planes; ++k) {
            bound = std::max(bound, c_norm_[k] + t_norm_[k] * level_distance);
          }
          bound_level = level;
        }
        if (bound * kSlack < best_.value) break;
      }
      VisitPoint(position, row, all);
    }
  }

  /// Branch and bound over the set's tree: a node is skipped for every plane whose bound
  /// over the node's ball, |c_k + q x t_k| + rho |t_k|, cannot reach the best so far.
  void SearchTree() {
    const PointTree& tree = set_.tree;
    lists_.assign(2, {});
    lists_[0].resize(planes_.size());
    std::iota(lists_[0].begin(), lists_[0].end(), 0);
    Visit(tree, 0, 0);
  }

  ExactMinRadius Result() const {
    ExactMinRadius result;
    if (best_.value <= 0.0) {
      result.radius = kInf;
      return result;
    }
    result.radius = 1.0 / best_.value;
    result.point = order_[best_.position];
    if (best_.axis < 0) {
      result.direction = best_.g / best_.value;
      return result;
    }
    const Eigen::Vector3d e = set_.cone_axes.row(best_.axis).transpose();
    const double along = best_.g.dot(e);
    const Eigen::Vector3d perpendicular = best_.g - along * e;
    const double across = perpendicular.norm();
    if (across * cos_alpha_ >= along * sin_alpha_ && across > 0.0) {
      // the worst direction lies on the cone boundary, turned from e towards g
      result.direction = cos_alpha_ * e + sin_alpha_ * perpendicular / across;
    } else {
      result.direction = best_.g.normalized();
    }
    return result;
  }

 private:
  struct Best {
    double value = 0.0;
    int position = std::numeric_limits<int>::max();
    int k = 0;
    int axis = -1;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
  };

  void Offer(double value, int position, int k, int axis, const Eigen::Vector3d& g) {
    if (!(value > 0.0)) return;
    if (value < best_.value) return;
    if (value == best_.value && std::tie(position, k, axis) >= std::tie(best_.position, best_.k,
                                                                         best_.axis)) {
      return;
    }
    best_ = {value, position, k, axis, g};
  }

  template <typename Planes>
  void VisitPoint(int position, int row, const Planes& ks) {
    const Eigen::Vector3d p = set_.p_RV.row(row).transpose();
    const double distance = p.norm();
    for (const int k : ks) {
      if ((c_norm_[k] + t_norm_[k] * distance) * kSlack < best_.value) continue;
      const Eigen::Vector3d g = planes_.c.row(k).transpose() + p.cross(planes_.t.row(k).transpose());
      const double norm2 = g.squaredNorm();
      const double norm = std::sqrt(norm2);
      if (set_.unrestricted) {
        Offer(norm, position, k, -1, g);
        continue;
      }
      if (norm * kSlack < best_.value) continue;  // no cone gives more than |g|
      for (int a = set_.cone_offsets[row]; a < set_.cone_offsets[row + 1]; ++a) {
        const Eigen::Vector3d e = set_.cone_axes.row(a).transpose();
        // max over u in the cone of u . g: |g| inside, the nearest boundary ray outside
        const double along = g.dot(e);
        const double across = std::sqrt(std::max(0.0, norm2 - along * along));
        const double value = across * cos_alpha_ >= along * sin_alpha_
                                 ? along * cos_alpha_ + across * sin_alpha_
                                 : norm;
        Offer(value, position, k, a, g);
      }
    }
  }

  /// The node's planes that may still beat the best, from the parent's list at `depth`.
  void Visit(const PointTree& tree, int index, int depth) {
    const PointTree::Node& node = tree.nodes[index];
    if (static_cast<int>(lists_.size()) < depth + 2) lists_.resize(depth + 2);
    const std::vector<int>& parent = lists_[depth];
    std::vector<int>& mine = lists_[depth + 1];
    mine.clear();
    const double q_norm = node.center.norm();
    // with cones: every axis of the node lies within `spread` of `axis`
    const bool cones = !set_.unrestricted && tree.cone_spread.size() == tree.nodes.size() &&
                       tree.cone_spread[index] < M_PI;
    const Eigen::Vector3d axis = cones ? tree.cone_axis[index] : Eigen::Vector3d::Zero();
    const double spread = cones ? tree.cone_spread[index] : M_PI;
    int lead = -1;
    double lead_bound = -1.0;
    for (const int k : parent) {
      const Eigen::Vector3d g =
          planes_.c.row(k).transpose() + node.center.cross(planes_.t.row(k).transpose());
      const double g_norm = g.norm();
      const double reach = node.radius * t_norm_[k];  // |g(p) - g(q)| over the node
      const double slack = 1e-12 * (c_norm_[k] + t_norm_[k] * (q_norm + node.radius));
      double bound = g_norm + reach;
      if (bound + slack < best_.value) continue;
      if (cones && g_norm > reach) {
        // u . g over u within alpha of an axis within spread of `axis`, g within
        // asin(reach / |g(q)|) of g(q)
        const double angle = std::acos(std::clamp(g.dot(axis) / g_norm, -1.0, 1.0));
        const double excess =
            angle - set_.half_angle - spread - std::asin(reach / g_norm) - 1e-9;
        if (excess > 0.0) bound *= std::cos(std::min(excess, 0.5 * M_PI));
      }
      bound += slack;
      if (bound < best_.value) continue;
      mine.push_back(k);
      if (bound > lead_bound) {
        lead_bound = bound;
        lead = k;
      }
    }
    if (mine.empty()) return;
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int position = tree.items[i];
        VisitPoint(position, order_[position], mine);
      }
      return;
    }
    // first the child where the most promising plane is larger
    auto along_lead = [&](int child) {
      return (planes_.c.row(lead).transpose() +
              tree.nodes[child].center.cross(planes_.t.row(lead).transpose()))
          .squaredNorm();
    };
    int first = node.left, second = node.right;
    if (along_lead(second) > along_lead(first)) std::swap(first, second);
    Visit(tree, first, depth + 1);
    Visit(tree, second, depth + 1);
  }

  const Hyperplanes& planes_;
  const DisturbanceSet& set_;
  const std::vector<int>& order_;
  std::vector<double> c_norm_, t_norm_;
  double cos_alpha_ = 1.0, sin_alpha_ = 0.0;
  Best best_;
  std::vector<std::vector<int>> lists_;  // the planes left per depth of the tree search
};

}  // namespace

ExactMinRadius ComputeExactMinRadius(const Hyperplanes& planes, const DisturbanceSet& set,
                                     ExactMinStrategy strategy) {
  GRASP_ASSERT(planes.size() == 0 || planes.beta.minCoeff() > 0.0);
  // the visiting order: the hull points, or every point by decreasing |p| (sorted here when
  // the set has no order of its own)
  const std::vector<int>* order = set.unrestricted ? &set.hull : &set.by_distance;
  std::vector<int> sorted;
  if (!set.unrestricted && static_cast<int>(set.by_distance.size()) != set.size()) {
    std::vector<std::pair<double, int>> by_distance(set.size());
    for (int i = 0; i < set.size(); ++i) by_distance[i] = {-set.p_RV.row(i).norm(), i};
    std::sort(by_distance.begin(), by_distance.end());
    for (const auto& [negative_distance, i] : by_distance) sorted.push_back(i);
    order = &sorted;
  }
  ExactMinSearch search(planes, set, *order);
  if (strategy == ExactMinStrategy::kTree && sorted.empty() && !set.tree.empty() &&
      set.tree.items.size() == order->size()) {
    search.SearchTree();
  } else {
    search.ScanInOrder();
  }
  return search.Result();
}

/// The hull's edges with their two faces, and the faces' normals, for silhouettes.
struct HullEdges {
  std::vector<std::array<int, 4>> edges;  // vertex a, vertex b, face 1, face 2
  Points3 face_normals;
};

HullEdges CollectHullEdges(const DisturbanceSet& set) {
  HullEdges out;
  const Triangles& triangles = set.hull_triangles;
  out.face_normals.resize(triangles.rows(), 3);
  std::vector<std::array<int, 3>> directed;  // min vertex, max vertex, face
  directed.reserve(3 * triangles.rows());
  for (int f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = set.p_RV.row(triangles(f, 0)).transpose();
    const Eigen::Vector3d b = set.p_RV.row(triangles(f, 1)).transpose();
    const Eigen::Vector3d c = set.p_RV.row(triangles(f, 2)).transpose();
    out.face_normals.row(f) = (b - a).cross(c - a).transpose();
    for (int e = 0; e < 3; ++e) {
      const int v0 = triangles(f, e), v1 = triangles(f, (e + 1) % 3);
      directed.push_back({std::min(v0, v1), std::max(v0, v1), f});
    }
  }
  std::sort(directed.begin(), directed.end());
  for (size_t i = 0; i + 1 < directed.size(); ++i) {
    if (directed[i][0] == directed[i + 1][0] && directed[i][1] == directed[i + 1][1]) {
      out.edges.push_back({directed[i][0], directed[i][1], directed[i][2], directed[i + 1][2]});
      ++i;
    }
  }
  return out;
}

double ComputeExactVolume(const Hyperplanes& planes, const DisturbanceSet& set) {
  GRASP_ASSERT(set.unrestricted);
  GRASP_ASSERT(planes.size() == 0 || planes.beta.minCoeff() > 0.0);
  // G = {g_k(p)}: p -> c_k + p x t_k flattens space along t_k, so per hyperplane only the
  // points on the hull's silhouette seen along t_k can be extreme (with no hull: the
  // extreme points of the projection, by a 2-D hull)
  std::vector<Eigen::Vector3d> g_points;
  const bool silhouettes = set.hull_triangles.rows() > 0;
  const HullEdges hull_edges = silhouettes ? CollectHullEdges(set) : HullEdges{};
  std::vector<Eigen::Vector2d> xy(set.hull.size());
  std::vector<double> face_side(set.hull_triangles.rows());
  std::vector<int> mark(set.size(), -1);
  for (int k = 0; k < planes.size(); ++k) {
    const Eigen::Vector3d c = planes.c.row(k).transpose();
    const Eigen::Vector3d t = planes.t.row(k).transpose();
    const double t_norm = t.norm();
    if (t_norm * set.r_max <= 1e-14 * c.norm()) {
      g_points.push_back(c);
      continue;
    }
    if (silhouettes) {
      for (size_t f = 0; f < face_side.size(); ++f)
        face_side[f] = hull_edges.face_normals.row(f).dot(t);
      for (const auto& [a, b, f1, f2] : hull_edges.edges) {
        if ((face_side[f1] > 0.0) == (face_side[f2] > 0.0) && face_side[f1] != 0.0 &&
            face_side[f2] != 0.0) {
          continue;
        }
        for (int row : {a, b}) {
          if (mark[row] == k) continue;
          mark[row] = k;
          g_points.push_back(c + set.p_RV.row(row).transpose().cross(t));
        }
      }
      continue;
    }
    const Eigen::Vector3d axis = t / t_norm;
    const Eigen::Vector3d e1 = axis.unitOrthogonal();
    const Eigen::Vector3d e2 = axis.cross(e1);
    for (size_t j = 0; j < set.hull.size(); ++j) {
      const Eigen::Vector3d p = set.p_RV.row(set.hull[j]).transpose();
      xy[j] = Eigen::Vector2d(p.dot(e1), p.dot(e2));
    }
    for (int j : ConvexHull2d(xy)) {
      const Eigen::Vector3d p = set.p_RV.row(set.hull[j]).transpose();
      g_points.push_back(c + p.cross(t));
    }
  }
  Points3 g(static_cast<int>(g_points.size()), 3);
  for (size_t i = 0; i < g_points.size(); ++i) g.row(i) = g_points[i].transpose();

  // the enclosed region is the polar of conv(G): its vertices are n / b for the facets
  // n . x <= b of conv(G)
  const auto hull = geometry::ComputeConvexHull(g);
  if (!hull) return -1.0;
  Points3 polar(hull->triangles.rows(), 3);
  int num_polar = 0;
  for (int f = 0; f < hull->triangles.rows(); ++f) {
    const Eigen::Vector3d a = g.row(hull->triangles(f, 0)).transpose();
    const Eigen::Vector3d b = g.row(hull->triangles(f, 1)).transpose();
    const Eigen::Vector3d c = g.row(hull->triangles(f, 2)).transpose();
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    // slivers of a triangulated facet carry no reliable plane; their siblings do
    if (normal.norm() <= 1e-12 * (b - a).norm() * (c - a).norm()) continue;
    const Eigen::Vector3d n = normal.normalized();
    const double offset = n.dot(a);
    if (!(offset > 0.0)) return -1.0;  // the origin is not inside conv(G)
    polar.row(num_polar++) = (n / offset).transpose();
  }
  const auto polar_hull = geometry::ComputeConvexHull(polar.topRows(num_polar));
  return polar_hull ? polar_hull->volume : -1.0;
}

double ComputeQuadratureVolume(const Surface& surface,
                               const Eigen::Ref<const Eigen::VectorXd>& weights) {
  GRASP_ASSERT(surface.radius.size() == weights.size());
  GRASP_ASSERT(surface.radius.allFinite());
  double volume = 0.0;
  for (Eigen::Index d = 0; d < surface.radius.size(); ++d) {
    volume += std::pow(surface.radius(d), 3) * weights(d);
  }
  return volume / 3.0;
}

}  // namespace grasp::evaluator
