#pragma once
/// @file
/// A ball tree over a list of points, for branch-and-bound searches over the disturbance
/// points (the exact minimum radius visits few of a large mesh's vertices with it).

#include <vector>

#include <Eigen/Core>

#include "geometry/types.h"

namespace grasp::evaluator {

/// Nodes bound their points by a ball; a node's points are items[begin, end).
struct PointTree {
  struct Node {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.0;  ///< >= |p - center| for every point of the node
    int begin = 0;
    int end = 0;
    int left = -1;  ///< children (-1 at a leaf)
    int right = -1;
  };
  std::vector<Node> nodes;  ///< nodes[0] is the root
  /// Optional, per node: a unit axis and an angle (radians) such that every cone axis of the
  /// node's points lies within that angle of it (pi: no bound). Empty when not computed.
  std::vector<Eigen::Vector3d> cone_axis;
  std::vector<double> cone_spread;
  /// Positions into the list the tree was built over (BuildPointTree's `order`).
  std::vector<int> items;
  bool empty() const { return nodes.empty(); }
};

/// The tree over the points `points.row(order[i])`; its items are the positions i.
/// Leaves hold at most `leaf_size` points (>= 1). Empty for an empty `order`.
PointTree BuildPointTree(const Points3& points, const std::vector<int>& order, int leaf_size = 8);

/// Fills the tree's cone bounds: the axes of point order[i] are rows
/// axes.row(offsets[order[i]]) .. axes.row(offsets[order[i] + 1] - 1).
void AddConeBounds(const Points3& axes, const std::vector<int>& offsets,
                   const std::vector<int>& order, PointTree* tree);

}  // namespace grasp::evaluator
