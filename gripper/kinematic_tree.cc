#include "gripper/kinematic_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace grasp::gripper {
namespace {

/// A rotation matrix R of a pose must have |R^T R - I| below this (max entry) and det > 0.
constexpr double kRotationTolerance = 1e-9;

/// A number for messages, with up to 10 significant digits.
std::string Number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

/// Whether X is finite and its linear part a rotation.
bool IsRigid(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return error < kRotationTolerance && R.determinant() > 0.0;
}

/// Whether every entry of `values` is at most `limit` in magnitude (false for NaN).
bool WithinMagnitude(const Eigen::Ref<const Eigen::MatrixXd>& values, double limit) {
  return values.size() == 0 || values.cwiseAbs().maxCoeff() <= limit;
}

/// " (at most LIMIT UNIT in magnitude)", for messages.
std::string Beyond(double limit, const std::string& unit) {
  std::ostringstream out;
  out << " (at most " << limit << (unit.empty() ? "" : " " + unit) << " in magnitude)";
  return out.str();
}

/// Throws std::invalid_argument "WHERE: WHAT 'NAME': PROBLEM".
[[noreturn]] void Fail(const KinematicTree& tree, int line, const std::string& what,
                       const std::string& name, const std::string& problem) {
  throw std::invalid_argument(WhereInSource(tree, line) + ": " + what + " '" + name +
                              "': " + problem);
}

/// Checks one piece of geometry of `link`; `role` is "collision" or "visual".
void CheckGeometry(const KinematicTree& tree, const Link& link, const LinkGeometry& geometry,
                   const std::string& role) {
  const std::string what = role + " " + ToString(geometry.kind);
  if (!IsRigid(geometry.X_LS)) {
    Fail(tree, link.line, "link", link.name,
         what + " has a pose that is not a finite rigid motion");
  }
  if (!WithinMagnitude(geometry.X_LS.translation(), kMaxTreeLength)) {
    const Eigen::Vector3d p = geometry.X_LS.translation();
    Fail(tree, link.line, "link", link.name,
         what + " origin " + Number(p.x()) + " " + Number(p.y()) + " " + Number(p.z()) +
             " is too far" + Beyond(kMaxTreeLength, "m"));
  }
  if (geometry.kind != GeometryKind::kMesh && !WithinMagnitude(geometry.size, kMaxTreeLength)) {
    Fail(tree, link.line, "link", link.name,
         what + " size " + Number(geometry.size.cwiseAbs().maxCoeff()) + " m is too large" +
             Beyond(kMaxTreeLength, "m"));
  }
  if (geometry.mesh != nullptr && !WithinMagnitude(geometry.mesh->vertices, kMaxTreeLength)) {
    Fail(tree, link.line, "link", link.name,
         what + " '" + geometry.source + "' has a vertex " +
             Number(geometry.mesh->vertices.cwiseAbs().maxCoeff()) + " m from its origin" +
             Beyond(kMaxTreeLength, "m") + "; is its scale right?");
  }
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  switch (geometry.kind) {
    case GeometryKind::kBox:
      if (!positive(geometry.size.x()) || !positive(geometry.size.y()) ||
          !positive(geometry.size.z())) {
        Fail(tree, link.line, "link", link.name,
             what + " size must be 3 positive finite numbers, got " + Number(geometry.size.x()) +
                 " " + Number(geometry.size.y()) + " " + Number(geometry.size.z()));
      }
      break;
    case GeometryKind::kSphere:
      if (!positive(geometry.size.x())) {
        Fail(tree, link.line, "link", link.name,
             what + " radius must be positive and finite, got " + Number(geometry.size.x()));
      }
      break;
    case GeometryKind::kCylinder:
      if (!positive(geometry.size.x()) || !positive(geometry.size.y())) {
        Fail(tree, link.line, "link", link.name,
             what + " radius and length must be positive and finite, got " +
                 Number(geometry.size.x()) + " and " + Number(geometry.size.y()));
      }
      break;
    case GeometryKind::kMesh:
      if (geometry.mesh == nullptr) {
        if (role == "collision") {
          Fail(tree, link.line, "link", link.name, what + " '" + geometry.source + "' has no mesh");
        }
      } else if (geometry.mesh->num_triangles() == 0) {
        Fail(tree, link.line, "link", link.name,
             what + " '" + geometry.source + "' has no triangles");
      }
      break;
  }
}

/// Names as a comma-separated list, for messages.
std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

const char* ToString(JointType type) {
  switch (type) {
    case JointType::kFixed:
      return "fixed";
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
  }
  return "unknown";
}

const char* ToString(GeometryKind kind) {
  switch (kind) {
    case GeometryKind::kBox:
      return "box";
    case GeometryKind::kCylinder:
      return "cylinder";
    case GeometryKind::kSphere:
      return "sphere";
    case GeometryKind::kMesh:
      return "mesh";
  }
  return "unknown";
}

std::string WhereInSource(const KinematicTree& tree, int line) {
  const std::string source = tree.source.empty() ? "kinematic tree" : tree.source;
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

namespace {

/// Checks that link and joint names are present and unique and the link geometry is valid;
/// fills the name indices.
void CheckNames(const KinematicTree& tree, std::map<std::string, int>* link_index,
                std::map<std::string, int>* joint_index) {
  for (int l = 0; l < tree.num_links(); ++l) {
    const Link& link = tree.links[l];
    if (link.name.empty()) {
      throw std::invalid_argument(WhereInSource(tree, link.line) + ": link " + std::to_string(l) +
                                  " has no name");
    }
    if (!link_index->emplace(link.name, l).second) {
      Fail(tree, link.line, "link", link.name, "the name is used by two links");
    }
    for (const LinkGeometry& geometry : link.collisions) {
      CheckGeometry(tree, link, geometry, "collision");
    }
    for (const LinkGeometry& geometry : link.visuals) CheckGeometry(tree, link, geometry, "visual");
  }
  for (int j = 0; j < tree.num_joints(); ++j) {
    const Joint& joint = tree.joints[j];
    if (joint.name.empty()) {
      throw std::invalid_argument(WhereInSource(tree, joint.line) + ": joint " + std::to_string(j) +
                                  " has no name");
    }
    if (!joint_index->emplace(joint.name, j).second) {
      Fail(tree, joint.line, "joint", joint.name, "the name is used by two joints");
    }
  }
}

/// Checks a joint's origin, limits and axis; sets the limits of fixed and continuous joints and
/// normalises the axis.
void CheckJointValues(const KinematicTree& tree, Joint* joint) {
  if (!IsRigid(joint->X_PJ)) {
    Fail(tree, joint->line, "joint", joint->name, "its origin is not a finite rigid motion");
  }
  if (!WithinMagnitude(joint->X_PJ.translation(), kMaxTreeLength)) {
    const Eigen::Vector3d p = joint->X_PJ.translation();
    Fail(tree, joint->line, "joint", joint->name,
         "its origin " + Number(p.x()) + " " + Number(p.y()) + " " + Number(p.z()) + " is too far" +
             Beyond(kMaxTreeLength, "m"));
  }
  switch (joint->type) {
    case JointType::kFixed:
      joint->lower = joint->upper = 0.0;
      break;
    case JointType::kRevolute:
    case JointType::kPrismatic:
      if (!std::isfinite(joint->lower) || !std::isfinite(joint->upper) ||
          joint->lower > joint->upper) {
        Fail(tree, joint->line, "joint", joint->name,
             "limits must be finite with lower <= upper, got [" + Number(joint->lower) + ", " +
                 Number(joint->upper) + "]");
      }
      if (std::abs(joint->lower) > kMaxTreeLength || std::abs(joint->upper) > kMaxTreeLength) {
        Fail(tree, joint->line, "joint", joint->name,
             "limits [" + Number(joint->lower) + ", " + Number(joint->upper) + "] are too large" +
                 Beyond(kMaxTreeLength, joint->type == JointType::kPrismatic ? "m" : "rad"));
      }
      break;
    case JointType::kContinuous:
      joint->lower = -std::numeric_limits<double>::infinity();
      joint->upper = std::numeric_limits<double>::infinity();
      break;
  }
  if (joint->type != JointType::kFixed) {
    const double norm = joint->axis_J.norm();
    if (!joint->axis_J.allFinite() || !(norm > 1e-12)) {
      Fail(tree, joint->line, "joint", joint->name,
           "its axis must be a finite non-zero vector, got " + Number(joint->axis_J.x()) + " " +
               Number(joint->axis_J.y()) + " " + Number(joint->axis_J.z()));
    }
    joint->axis_J /= norm;
  }
}

/// Each joint: its parent and child links (every link the child of one joint at most), its
/// values.
void ConnectJoints(const std::map<std::string, int>& link_index, KinematicTree* tree) {
  for (Link& link : tree->links) link.parent_joint = -1;
  for (int j = 0; j < tree->num_joints(); ++j) {
    Joint& joint = tree->joints[j];
    const auto parent = link_index.find(joint.parent_link);
    if (parent == link_index.end()) {
      Fail(*tree, joint.line, "joint", joint.name,
           "its parent link '" + joint.parent_link + "' is not a link of the tree");
    }
    const auto child = link_index.find(joint.child_link);
    if (child == link_index.end()) {
      Fail(*tree, joint.line, "joint", joint.name,
           "its child link '" + joint.child_link + "' is not a link of the tree");
    }
    if (parent->second == child->second) {
      Fail(*tree, joint.line, "joint", joint.name,
           "link '" + joint.parent_link + "' is both its parent and its child (a loop)");
    }
    joint.parent = parent->second;
    joint.child = child->second;
    Link& child_link = tree->links[joint.child];
    if (child_link.parent_joint >= 0) {
      const Joint& other = tree->joints[child_link.parent_joint];
      Fail(*tree, joint.line, "joint", joint.name,
           "link '" + child_link.name + "' is already the child of joint '" + other.name +
               "': a link has one parent, so the joints form a loop in the kinematic tree");
    }
    child_link.parent_joint = j;
    CheckJointValues(*tree, &joint);
  }
}

/// The root: the one link that is no joint's child.
void FindRoot(KinematicTree* tree) {
  std::vector<std::string> roots;
  for (int l = 0; l < tree->num_links(); ++l) {
    if (tree->links[l].parent_joint < 0) {
      roots.push_back(tree->links[l].name);
      if (roots.size() == 1) tree->root = l;
    }
  }
  if (roots.empty()) {
    throw std::invalid_argument(
        WhereInSource(*tree, 0) +
        ": every link is a joint's child, so the joints form a loop in the kinematic tree");
  }
  if (roots.size() > 1) {
    throw std::invalid_argument(WhereInSource(*tree, 0) + ": " + std::to_string(roots.size()) +
                                " links are no joint's child (" + JoinNames(roots) +
                                "): the tree must have one root link");
  }
}

/// Joints parents first, breadth first from the root; a link not reached is on a loop.
void OrderJoints(KinematicTree* tree) {
  std::vector<std::vector<int>> child_joints(tree->links.size());
  for (int j = 0; j < tree->num_joints(); ++j) child_joints[tree->joints[j].parent].push_back(j);
  tree->joint_order.clear();
  std::vector<int> frontier = {tree->root};
  std::vector<char> reached(tree->links.size(), 0);
  reached[tree->root] = 1;
  for (std::size_t next = 0; next < frontier.size(); ++next) {
    for (int j : child_joints[frontier[next]]) {
      tree->joint_order.push_back(j);
      frontier.push_back(tree->joints[j].child);
      reached[tree->joints[j].child] = 1;
    }
  }
  for (int j = 0; j < tree->num_joints(); ++j) {
    const Joint& joint = tree->joints[j];
    if (!reached[joint.child]) {
      Fail(*tree, joint.line, "joint", joint.name,
           "link '" + joint.child_link + "' is not reachable from the root link '" +
               tree->links[tree->root].name + "': the joints form a loop in the kinematic tree");
    }
  }
  // chain length: joints between the root and each link (joint_order is breadth first)
  std::vector<int> depth(tree->links.size(), 0);
  for (int j : tree->joint_order) {
    const Joint& joint = tree->joints[j];
    depth[joint.child] = depth[joint.parent] + 1;
    if (depth[joint.child] > kMaxTreeDepth) {
      Fail(*tree, joint.line, "joint", joint.name,
           "link '" + joint.child_link + "' is more than " + std::to_string(kMaxTreeDepth) +
               " joints from the root link");
    }
  }
}

/// Mimics: an existing, moving joint other than itself, finite coefficients; the actuated
/// joints.
void ResolveMimics(const std::map<std::string, int>& joint_index, KinematicTree* tree) {
  tree->actuated.clear();
  for (int j = 0; j < tree->num_joints(); ++j) {
    Joint& joint = tree->joints[j];
    if (!joint.mimic) {
      if (joint.type != JointType::kFixed) tree->actuated.push_back(j);
      continue;
    }
    JointMimic& mimic = *joint.mimic;
    if (joint.type == JointType::kFixed) {
      Fail(*tree, joint.line, "joint", joint.name, "a fixed joint cannot mimic another joint");
    }
    const auto target = joint_index.find(mimic.joint);
    if (target == joint_index.end()) {
      Fail(*tree, joint.line, "joint", joint.name,
           "it mimics joint '" + mimic.joint + "', which the tree lacks");
    }
    if (target->second == j) Fail(*tree, joint.line, "joint", joint.name, "it mimics itself");
    if (tree->joints[target->second].type == JointType::kFixed) {
      Fail(*tree, joint.line, "joint", joint.name,
           "it mimics joint '" + mimic.joint + "', which is fixed");
    }
    if (!std::isfinite(mimic.multiplier) || !std::isfinite(mimic.offset)) {
      Fail(*tree, joint.line, "joint", joint.name,
           "its mimic multiplier and offset must be finite, got " + Number(mimic.multiplier) +
               " and " + Number(mimic.offset));
    }
    if (std::abs(mimic.multiplier) > kMaxMimicMultiplier ||
        std::abs(mimic.offset) > kMaxTreeLength) {
      Fail(*tree, joint.line, "joint", joint.name,
           "its mimic multiplier " + Number(mimic.multiplier) + " or offset " +
               Number(mimic.offset) + " is too large (at most " + Number(kMaxMimicMultiplier) +
               " and " + Number(kMaxTreeLength) + " in magnitude)");
    }
    mimic.index = target->second;
  }
}

/// The range of every joint's value, mimics following their joints (in mimic_order); a
/// prismatic joint's, when bounded, must stay within kMaxTreeLength m.
void CheckMimicTravel(KinematicTree* tree) {
  std::vector<std::pair<double, double>> range(tree->joints.size());
  for (int j = 0; j < tree->num_joints(); ++j) {
    range[j] = {tree->joints[j].lower, tree->joints[j].upper};
  }
  for (const int j : tree->mimic_order) {
    const Joint& joint = tree->joints[j];
    const JointMimic& mimic = *joint.mimic;
    const auto [lower, upper] = range[mimic.index];
    // 0 * inf is NaN: a zero multiplier gives the offset alone
    const double a = mimic.multiplier == 0.0 ? 0.0 : mimic.multiplier * lower;
    const double b = mimic.multiplier == 0.0 ? 0.0 : mimic.multiplier * upper;
    range[j] = {std::min(a, b) + mimic.offset, std::max(a, b) + mimic.offset};
    const double travel = std::max(std::abs(range[j].first), std::abs(range[j].second));
    // a chain from a continuous joint is unbounded by design; bounded ones must stay in reach
    if (joint.type == JointType::kPrismatic && std::isfinite(travel) && travel > kMaxTreeLength) {
      Fail(*tree, joint.line, "joint", joint.name,
           "its mimic moves it up to " + Number(travel) + " m" + Beyond(kMaxTreeLength, "m"));
    }
  }
}

/// Mimics after the joints they follow; a chain that never reaches an actuated joint is a
/// cycle.
void OrderMimics(KinematicTree* tree) {
  tree->mimic_order.clear();
  std::vector<int> state(tree->joints.size(), 0);  // 0 unvisited, 1 on the path, 2 done
  for (int start = 0; start < tree->num_joints(); ++start) {
    if (!tree->joints[start].mimic || state[start] == 2) continue;
    std::vector<int> path;
    int j = start;
    while (tree->joints[j].mimic && state[j] == 0) {
      state[j] = 1;
      path.push_back(j);
      j = tree->joints[j].mimic->index;
    }
    if (state[j] == 1) {
      const Joint& joint = tree->joints[j];
      Fail(*tree, joint.line, "joint", joint.name,
           "its mimic chain returns to it (mimic joints form a cycle)");
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      state[*it] = 2;
      tree->mimic_order.push_back(*it);
    }
  }
}

}  // namespace

KinematicTree BuildKinematicTree(KinematicTree tree) {
  const std::string where = WhereInSource(tree, 0);
  if (tree.links.empty()) throw std::invalid_argument(where + ": the tree has no links");
  if (tree.links.size() > static_cast<std::size_t>(kMaxTreeLinks)) {
    throw std::invalid_argument(where + ": the tree has " + std::to_string(tree.links.size()) +
                                " links; at most " + std::to_string(kMaxTreeLinks) +
                                " are accepted");
  }
  std::map<std::string, int> link_index, joint_index;
  CheckNames(tree, &link_index, &joint_index);
  ConnectJoints(link_index, &tree);
  FindRoot(&tree);
  OrderJoints(&tree);
  ResolveMimics(joint_index, &tree);
  OrderMimics(&tree);
  CheckMimicTravel(&tree);
  return tree;
}

int FindLink(const KinematicTree& tree, const std::string& name) {
  for (int l = 0; l < tree.num_links(); ++l) {
    if (tree.links[l].name == name) return l;
  }
  return -1;
}

int FindJoint(const KinematicTree& tree, const std::string& name) {
  for (int j = 0; j < tree.num_joints(); ++j) {
    if (tree.joints[j].name == name) return j;
  }
  return -1;
}

int LinkIndex(const KinematicTree& tree, const std::string& name) {
  const int index = FindLink(tree, name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Link& link : tree.links) names.push_back(link.name);
    throw std::invalid_argument(WhereInSource(tree, 0) + ": link '" + name +
                                "': no such link (the links are " + JoinNames(names) + ")");
  }
  return index;
}

int JointIndex(const KinematicTree& tree, const std::string& name) {
  const int index = FindJoint(tree, name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Joint& joint : tree.joints) names.push_back(joint.name);
    throw std::invalid_argument(WhereInSource(tree, 0) + ": joint '" + name +
                                "': no such joint (the joints are " + JoinNames(names) + ")");
  }
  return index;
}

}  // namespace grasp::gripper
