#pragma once
/// @file
/// The MuJoCo scene of one grasp as MJCF text: the object as a free body of convex pieces, the
/// gripper's palm as a free body welded to a mocap target at the grasp pose, and its fingers on
/// slide joints driven by motors. README.md, "Physics validation", documents every constant.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "evaluator/contact.h"
#include "geometry/mesh.h"
#include "gripper/collision.h"
#include "gripper/gripper.h"
#include "gripper/kinematic_gripper.h"
#include "validate/validate_params.h"

namespace grasp::validate {

/// Mass, centroid and inertia of a solid of uniform density.
struct RigidInertia {
  double volume = 0.0;                              ///< m^3
  double mass = 0.0;                                ///< kg
  Eigen::Vector3d p_OCm = Eigen::Vector3d::Zero();  ///< centre of mass, in O
  Eigen::Matrix3d I_Cm = Eigen::Matrix3d::Zero();   ///< kg m^2, about p_OCm, axes of O
};

/// The inertia of the closed, outward-oriented `mesh` (divergence theorem over its signed
/// tetrahedra) with `density` kg/m^3, or scaled to `mass` when mass > 0.
/// @throws std::invalid_argument if the enclosed volume is not positive.
RigidInertia ComputeRigidInertia(const geometry::TriangleMesh& mesh, double density,
                                 double mass = 0.0);

/// Masses of the simulated gripper (kg): a palm heavy enough to stay where the weld holds it,
/// light fingers.
constexpr double kPalmMass = 1.0;
constexpr double kFingerMass = 0.05;

/// What the scene is made of.
struct SceneInput {
  /// Convex collision pieces of the object, their points in O (MuJoCo collides each piece
  /// by its convex hull).
  std::vector<Points3> parts;
  RigidInertia inertia;
  gripper::Gripper gripper;  ///< any of BuildScene's (below)
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  double opening = 0.0;  ///< m, parallel jaw: initial distance between the pad faces
  /// Hand: fingertip centres in G the fingers start from (one per finger); a finger starting
  /// at its closed end is fixed there (it touched nothing when planned).
  std::vector<Eigen::Vector3d> p_GTips;
  /// URDF gripper: the full joint vector at the grasp (where the contact links touch) and at
  /// the open end.
  Eigen::VectorXd q;
  Eigen::VectorXd q_open;
  /// URDF hand: the planned contacts (in O) and the link each lies on: they say which fingers
  /// close and how the squeeze maps to their joints.
  std::vector<evaluator::Contact> contacts;
  std::vector<int> contact_links;
  double squeeze = 0.0;  ///< N, each finger's closing force (sets the joint damping)
  /// A scene plan's surroundings (SimScene): the obstacles' convex pieces (points in O), the
  /// support, and the up direction of gravity.
  std::vector<Points3> obstacles;
  std::optional<gripper::Plane> support;
  Eigen::Vector3d up_O = Eigen::Vector3d::UnitZ();
  ValidateParams params;
};

/// Names in the scene, for looking up ids.
inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kPalmBody = "palm";
inline constexpr const char* kLeftBody = "left_finger";
inline constexpr const char* kRightBody = "right_finger";
inline constexpr const char* kTargetBody = "target";
/// The weld holding the object in place while the fingers close.
inline constexpr const char* kHoldWeld = "hold";
/// Hand fingertip body i is "finger" + i (its joint and motor too).
inline constexpr const char* kFingerPrefix = "finger";

/// True when a hand finger starting at `p_GTip` can move (it is not at its closed end).
bool FingerMoves(const gripper::FingerParams& finger, const Eigen::Vector3d& p_GTip);

/// How many of a URDF hand's fingers carry one of the links in `contact_links` (the fingers
/// that close in the simulation).
int ClosingFingers(const gripper::KinematicGripper& gripper, const std::vector<int>& contact_links);

/// A pad element: one box of a pad's grid, a Winkler spring whose stiffness is set after
/// compiling (SetPadStiffness in validate.cc; docs/simulation-model.md).
struct PadElement {
  std::string geom;   ///< its geom's name
  double area = 0.0;  ///< m^2, its face pressing the object
};

/// The impedance d of the pad elements' contacts: solimp = (d, d, ...) makes it constant, so
/// the static contact force is kappa x penetration with kappa = s / ((1 - d) tran) for a direct
/// solref (-s, -b) (docs/simulation-model.md derives it from MuJoCo's soft-constraint model).
constexpr double kPadImpedance = 0.5;
/// MuJoCo's impratio, the friction-to-normal impedance ratio: friction's regularizer is this
/// much smaller than the normal one, so a steady tangential load below mu N does not creep.
constexpr double kImpRatio = 1000.0;

/// A scene: its MJCF and how the trials drive it.
struct Scene {
  std::string mjcf;  ///< World = O; gravity is off (the trials switch it on)
  /// Per motor, in the document's order: the control that applies the squeeze (N on a slide
  /// joint, N m on a hinge).
  std::vector<double> ctrl;
  /// Joints (by name) and their values to set before the first step: a URDF gripper's start
  /// (its bodies sit at the joints' zero).
  std::vector<std::pair<std::string, double>> start;
  /// Per finger (a jaw's two, a hand's each): the bodies whose contacts with the object are
  /// that finger's, and whether it closes (it must touch after settling).
  std::vector<std::vector<std::string>> finger_bodies;
  std::vector<char> finger_closes;
  /// A joint equality, inactive at the start, that makes joint1 follow joint2 at `ratio` from
  /// where both are when it is switched on (its constant is set then).
  struct Coupling {
    std::string equality, joint1, joint2;
    double ratio = 1.0;
  };
  /// URDF hands: each closing finger's lead coupled to the first one's, switched on once the
  /// fingers touch.
  std::vector<Coupling> couplings;
  /// The jaw pads' elements (none for a hand's fingertips).
  std::vector<PadElement> pad_elements;
};

/// The scene of one grasp.
///
/// URDF grippers are their links and joints: each closing motion (the jaw's, or a hand finger's
/// with a planned contact) moves its actuated joints along the planner's straight joint path,
/// its lead joint driven by a motor whose torque does the squeeze's work at the contact points
/// (a jaw's pad centres, a finger's planned contacts), the other joints following by equality
/// constraints, mimic joints by their multiplier and offset; the joints that do not close stay
/// at the plan's values. The fingers start 2 mm outside their touch.
/// @pre the gripper is a YAML parallel jaw (boxes or collision meshes), a URDF gripper with q and
///      q_open of the tree's joint count, or a built-in hand with p_GTips.size() == its fingers.
Scene BuildScene(const SceneInput& input);

/// BuildScene(input).mjcf.
std::string BuildSceneMjcf(const SceneInput& input);

}  // namespace grasp::validate
