#include "evaluator/point_tree.h"

#include <algorithm>
#include <cmath>

#include "common/assert.h"

namespace grasp::evaluator {
namespace {

/// Splits items[begin, end) of node `index` at the median of its box's longest axis.
void Split(const Points3& points, const std::vector<int>& order, int leaf_size, int index,
           PointTree* tree) {
  const int begin = tree->nodes[index].begin, end = tree->nodes[index].end;
  auto point = [&](int item) { return points.row(order[item]).transpose(); };
  Eigen::Vector3d lo = point(tree->items[begin]), hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(point(tree->items[i]));
    hi = hi.cwiseMax(point(tree->items[i]));
  }
  const Eigen::Vector3d center = 0.5 * (lo + hi);
  double radius = 0.0;
  for (int i = begin; i < end; ++i) {
    radius = std::max(radius, (point(tree->items[i]) - center).norm());
  }
  tree->nodes[index].center = center;
  tree->nodes[index].radius = radius;
  if (end - begin <= leaf_size || radius == 0.0) return;
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(tree->items.begin() + begin, tree->items.begin() + middle,
                   tree->items.begin() + end, [&](int a, int b) {
                     const double pa = points(order[a], axis), pb = points(order[b], axis);
                     return pa < pb || (pa == pb && a < b);
                   });
  const int left = static_cast<int>(tree->nodes.size());
  tree->nodes.push_back({Eigen::Vector3d::Zero(), 0.0, begin, middle, -1, -1});
  tree->nodes.push_back({Eigen::Vector3d::Zero(), 0.0, middle, end, -1, -1});
  tree->nodes[index].left = left;
  tree->nodes[index].right = left + 1;
  Split(points, order, leaf_size, left, tree);
  Split(points, order, leaf_size, left + 1, tree);
}

}  // namespace

PointTree BuildPointTree(const Points3& points, const std::vector<int>& order, int leaf_size) {
  GRASP_ASSERT(leaf_size >= 1);
  PointTree tree;
  if (order.empty()) return tree;
  const int n = static_cast<int>(order.size());
  tree.items.resize(n);
  for (int i = 0; i < n; ++i) tree.items[i] = i;
  tree.nodes.reserve(2 * (n / leaf_size + 1));
  tree.nodes.push_back({Eigen::Vector3d::Zero(), 0.0, 0, n, -1, -1});
  Split(points, order, leaf_size, 0, &tree);
  return tree;
}

void AddConeBounds(const Points3& axes, const std::vector<int>& offsets,
                   const std::vector<int>& order, PointTree* tree) {
  const int num_nodes = static_cast<int>(tree->nodes.size());
  tree->cone_axis.assign(num_nodes, Eigen::Vector3d::UnitZ());
  tree->cone_spread.assign(num_nodes, M_PI);
  for (int index = 0; index < num_nodes; ++index) {
    const PointTree::Node& node = tree->nodes[index];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = node.begin; i < node.end; ++i) {
      const int row = order[tree->items[i]];
      for (int a = offsets[row]; a < offsets[row + 1]; ++a) sum += axes.row(a).transpose();
    }
    if (!(sum.norm() > 1e-9)) continue;
    const Eigen::Vector3d axis = sum.normalized();
    double spread = 0.0;
    for (int i = node.begin; i < node.end; ++i) {
      const int row = order[tree->items[i]];
      for (int a = offsets[row]; a < offsets[row + 1]; ++a) {
        const double c = std::clamp(axis.dot(axes.row(a).transpose()), -1.0, 1.0);
        spread = std::max(spread, std::acos(c));
      }
    }
    tree->cone_axis[index] = axis;
    tree->cone_spread[index] = std::min(M_PI, spread + 1e-9);
  }
}

}  // namespace grasp::evaluator
