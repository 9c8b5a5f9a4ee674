#include "validate/mjcf_scene.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "evaluator/pad_material.h"
#include "gripper/forward_kinematics.h"
#include "gripper/kinematic_gripper.h"
#include "gripper/tree_collision.h"
#include "validate/mjcf_surroundings.h"
#include "validate/mjcf_text.h"

namespace grasp::validate {
namespace {

/// A box geom of full extents `size` centred at `p`, colliding with the object only.
void Box(std::ostringstream& out, const Eigen::Vector3d& size, const Eigen::Vector3d& p,
         const char* cls) {
  out << "        <geom class=\"" << cls << "\" type=\"box\" size=\"" << Vec(0.5 * size)
      << "\" pos=\"" << Vec(p) << "\"/>\n";
}

/// A pad element's probe: its box is this fraction of the cell's width and height (and the
/// pad's full depth), centred on the cell. MuJoCo's convex collision reports the deepest point
/// of a pair, so a full-cell box on a curved object would press with the cell's deepest
/// indentation; the probe samples the indentation at the cell's centre, as the Winkler model
/// integrated by the midpoint rule does (docs/simulation-model.md).
constexpr double kProbeFraction = 0.1;

/// A pad element "pad<k>" of a cell of full extents `size` (its face x by z presses along y)
/// at `pose` ("pos=... [quat=...]" in its body): a probe box (kProbeFraction) of class
/// padcell, with priority over the object, so that its condim 4, friction (mu, and the
/// torsional mu x the cell's mean radius), solimp and solref reach the contact; its solref is
/// a placeholder until SetPadStiffness (validate.cc) makes it a spring of the cell's area.
void PadCell(std::ostringstream& out, const SceneInput& in, const Eigen::Vector3d& size,
             const std::string& pose, Scene* scene) {
  const double mu = in.params.mu;
  const double spin = mu * evaluator::RectangleMeanRadius(size.x(), size.z());
  const std::string name = "pad" + std::to_string(scene->pad_elements.size());
  const Eigen::Vector3d probe(kProbeFraction * size.x(), size.y(), kProbeFraction * size.z());
  out << "        <geom name=\"" << name << "\" class=\"padcell\" type=\"box\" size=\""
      << Vec(0.5 * probe) << "\" " << pose << " friction=\"" << Num(mu) << " " << Num(spin)
      << " 0\"/>\n";
  scene->pad_elements.push_back({name, size.x() * size.z()});
}

/// A finger body: pads (a grid of small boxes) in front, the finger box behind them. `side`
/// is +1 (left, +y_G) or -1 (right).
void Finger(std::ostringstream& out, const SceneInput& in, int side, const char* name,
            Scene* scene) {
  const gripper::ParallelJawParams& jaw = in.gripper.jaw;
  const ValidateParams& p = in.params;
  const double y0 = side * 0.5 * in.opening;
  // the joint opens the finger along +-y_G; closing to the centre is its lower limit
  const double close = -0.5 * in.opening;
  const double open = 0.5 * std::max(jaw.max_opening - in.opening, 0.0);
  const double damping = in.squeeze / p.finger_speed;
  out << "      <body name=\"" << name << "\" pos=\"0 " << Num(y0) << " 0\">\n"
      << "        <joint name=\"" << name << "\" type=\"slide\" axis=\"0 " << side
      << " 0\" limited=\"true\" range=\"" << Num(close) << " " << Num(open) << "\" damping=\""
      << Num(damping) << "\"/>\n"
      << "        <inertial pos=\"0 " << Num(side * 0.5 * jaw.finger_thickness) << " 0\" mass=\""
      << Num(kFingerMass) << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n";
  // pads: pad_grid^2 boxes tiling the pad face, the face at the body origin (each touches
  // the object in at most one point, so a flat face is touched in several)
  const int n = p.pad_grid;
  const double r = p.pad_depth;
  const Eigen::Vector3d cell(jaw.pad_width / n, r, jaw.pad_height / n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d c(-0.5 * jaw.pad_width + (i + 0.5) * cell.x(), side * 0.5 * r,
                              -0.5 * jaw.pad_height + (j + 0.5) * cell.z());
      PadCell(out, in, cell, "pos=\"" + Vec(c) + "\"", scene);
    }
  }
  // the finger behind the pads: its collision meshes (JawMeshAssets), else its box from the
  // fingertip back
  const gripper::JawPart part =
      side > 0 ? gripper::JawPart::kLeftFinger : gripper::JawPart::kRightFinger;
  for (std::size_t i = 0; i < jaw.meshes.size(); ++i) {
    if (jaw.meshes[i].part != part) continue;
    out << "        <geom class=\"hand\" type=\"mesh\" mesh=\"jaw" << i << "\"/>\n";
  }
  if (jaw.meshes.empty()) {
    const double tip_z = 0.5 * jaw.pad_height;
    const Eigen::Vector3d finger(jaw.pad_width, jaw.finger_thickness, jaw.finger_length);
    Box(out, finger,
        Eigen::Vector3d(0.0, side * (r + 0.5 * jaw.finger_thickness),
                        tip_z - 0.5 * jaw.finger_length),
        "hand");
  }
  out << "      </body>\n";
}

/// A mesh jaw's collision meshes as assets "jaw<i>", their points in the body they ride on:
/// the palm's in G, a finger's in its body (whose origin is its pad face), moved back behind
/// the pad grid as the finger box is.
void JawMeshAssets(std::ostringstream& assets, const SceneInput& in) {
  const gripper::ParallelJawParams& jaw = in.gripper.jaw;
  for (std::size_t i = 0; i < jaw.meshes.size(); ++i) {
    const gripper::GripperMesh& m = jaw.meshes[i];
    // a finger part at zero opening is where its body frame puts it at any opening
    const double side = m.part == gripper::JawPart::kLeftFinger    ? 1.0
                        : m.part == gripper::JawPart::kRightFinger ? -1.0
                                                                   : 0.0;
    const Eigen::Vector3d back(0.0, side * in.params.pad_depth, 0.0);
    assets << "    <mesh name=\"jaw" << i << "\" vertex=\"";
    for (int v = 0; v < m.mesh.vertices.rows(); ++v) {
      assets << (v ? " " : "") << Vec(m.X_GP * Eigen::Vector3d(m.mesh.vertices.row(v)) + back);
    }
    assets << "\"/>\n";
  }
}

/// A hand's fingertip: a sphere on a slide joint along its closing path, from the start
/// position to the closed end; fixed when it starts there.
void Fingertip(std::ostringstream& out, const SceneInput& in, int i) {
  const gripper::FingerParams& finger = in.gripper.hand.fingers[i];
  const Eigen::Vector3d start = in.p_GTips[i];
  const Eigen::Vector3d path = finger.p_GClosed - finger.p_GOpen;
  const Eigen::Vector3d axis = path.normalized();
  const std::string name = kFingerPrefix + std::to_string(i);
  out << "      <body name=\"" << name << "\" pos=\"" << Vec(start) << "\">\n";
  if (FingerMoves(finger, start)) {
    const double back = (finger.p_GOpen - start).dot(axis);
    const double ahead = (finger.p_GClosed - start).dot(axis);
    out << "        <joint name=\"" << name << "\" type=\"slide\" axis=\"" << Vec(axis)
        << "\" limited=\"true\" range=\"" << Num(std::min(back, 0.0)) << " "
        << Num(std::max(ahead, 0.0)) << "\" damping=\"" << Num(in.squeeze / in.params.finger_speed)
        << "\"/>\n";
  }
  out << "        <inertial pos=\"0 0 0\" mass=\"" << Num(kFingerMass)
      << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n"
      << "        <geom class=\"pad\" type=\"sphere\" size=\"" << Num(in.gripper.hand.tip_radius)
      << "\"/>\n      </body>\n";
}

/// A posed collision shape as a geom of class `cls`; meshes become assets "m<index>" (their
/// points in G, MuJoCo takes the hull).
void ShapeGeom(std::ostringstream& out, std::ostringstream& assets, int* mesh_count,
               const gripper::CollisionShape& shape, const char* cls) {
  const std::string pose =
      "pos=\"" + Vec(shape.X_GS.translation()) + "\" quat=\"" + Quat(shape.X_GS.linear()) + "\"";
  switch (shape.kind) {
    case gripper::ShapeKind::kBox:
      out << "        <geom class=\"" << cls << "\" type=\"box\" size=\"" << Vec(0.5 * shape.size)
          << "\" " << pose << "/>\n";
      break;
    case gripper::ShapeKind::kSphere:
      out << "        <geom class=\"" << cls << "\" type=\"sphere\" size=\"" << Num(shape.size.x())
          << "\" " << pose << "/>\n";
      break;
    case gripper::ShapeKind::kCapsule:
    case gripper::ShapeKind::kCylinder:
      out << "        <geom class=\"" << cls << "\" type=\""
          << (shape.kind == gripper::ShapeKind::kCapsule ? "capsule" : "cylinder") << "\" size=\""
          << Num(shape.size.x()) << " " << Num(0.5 * shape.size.y()) << "\" " << pose << "/>\n";
      break;
    case gripper::ShapeKind::kMesh: {
      if (shape.mesh == nullptr) break;
      const Points3& v = shape.mesh->mesh().vertices;
      assets << "    <mesh name=\"m" << *mesh_count << "\" vertex=\"";
      for (int i = 0; i < v.rows(); ++i) {
        assets << (i ? " " : "") << Vec(shape.X_GS * Eigen::Vector3d(v.row(i).transpose()));
      }
      assets << "\"/>\n";
      out << "        <geom class=\"" << cls << "\" type=\"mesh\" mesh=\"m" << *mesh_count
          << "\"/>\n";
      ++*mesh_count;
      break;
    }
  }
}

/// m, a URDF gripper's closing fingers start this far (plus a jaw's pad grid) outside their
/// touch.
constexpr double kBackOff = 0.002;
/// Step in s of the central differences of the contact speeds.
constexpr double kSpeedStep = 1e-6;

/// "link" + the link's index: a URDF link's body (URDF names may clash with the scene's).
std::string LinkBody(int link) { return "link" + std::to_string(link); }
std::string JointName(int joint) { return "joint" + std::to_string(joint); }

/// One closing motion of a URDF gripper (the jaw, or one finger of a hand): its actuated joints
/// move along their straight path q_a(s) = q_open + s (q_closed - q_open). The lead joint (the
/// one moving most) carries the motor; the others follow it through equality constraints.
struct Drive {
  std::vector<int> actuated;  ///< indices into q_a, the lead first
  double s_grasp = 0.0;       ///< s at the planned grasp
  double s_start = 0.0;       ///< s the simulation starts from (backed off)
  /// m per unit s: the contact points' speed along their pushing normals at s_grasp, summed
  /// over the points (a jaw's two pad centres, a finger's planned contacts), and their count.
  double normal_speed = 0.0;
  int points = 0;
};

/// The normal speed of a body-fixed point of `link` along the unit `n_G` at s, the actuated
/// vector given by `at(s)`, by central differences.
template <typename PathAt>
double NormalSpeed(const gripper::KinematicGripper& k, int link, const Eigen::Vector3d& p_L,
                   const Eigen::Vector3d& n_G, double s, const PathAt& at) {
  const double lo = std::max(0.0, s - kSpeedStep), hi = std::min(1.0, s + kSpeedStep);
  auto point = [&](double t) {
    const std::vector<Eigen::Isometry3d> X_RL =
        gripper::ComputeLinkPoses(k.tree(), gripper::JointValuesFromActuated(k.tree(), at(t)));
    return Eigen::Vector3d(k.X_GR * X_RL[link] * p_L);
  };
  return (point(hi) - point(lo)).dot(n_G) / (hi - lo);
}

/// The actuated part of a full joint vector.
Eigen::VectorXd ActuatedOf(const gripper::KinematicTree& tree, const Eigen::VectorXd& q) {
  Eigen::VectorXd q_a(tree.num_actuated());
  for (int a = 0; a < tree.num_actuated(); ++a) q_a(a) = q(tree.actuated[a]);
  return q_a;
}

/// The drives of a URDF gripper at the grasp: the jaw's one, or one per hand finger with a
/// planned contact. Fingers without one stay where the plan put them.
std::vector<Drive> UrdfDrives(const SceneInput& in, std::vector<int>* finger_of_drive) {
  const gripper::KinematicGripper& k = *in.gripper.kinematic;
  const gripper::KinematicTree& tree = k.tree();
  const Eigen::VectorXd span = k.q_closed - k.q_open;
  const Eigen::VectorXd q_a = ActuatedOf(tree, in.q);
  auto make = [&](const std::vector<int>& joints) {
    Drive d;
    for (int a : joints) {
      if (span(a) != 0.0) d.actuated.push_back(a);
    }
    std::stable_sort(d.actuated.begin(), d.actuated.end(),
                     [&](int a, int b) { return std::abs(span(a)) > std::abs(span(b)); });
    if (!d.actuated.empty()) {
      const int lead = d.actuated.front();
      d.s_grasp = std::clamp((q_a(lead) - k.q_open(lead)) / span(lead), 0.0, 1.0);
    }
    return d;
  };
  std::vector<Drive> drives;
  if (in.gripper.kind == gripper::GripperKind::kParallelJaw) {
    std::vector<int> all(tree.num_actuated());
    for (int a = 0; a < tree.num_actuated(); ++a) all[a] = a;
    Drive d = make(all);
    if (d.actuated.empty()) return drives;  // nothing closes (BuildKinematicGripper forbids it)
    auto at = [&](double s) { return gripper::ActuatedAlongPath(k, s); };
    for (int pad = 0; pad < 2; ++pad) {
      const std::vector<Eigen::Isometry3d> X_RL =
          gripper::ComputeLinkPoses(tree, gripper::JointValuesFromActuated(tree, at(d.s_grasp)));
      const Eigen::Vector3d n_G = gripper::PadFaceInG(k, pad, X_RL).linear().col(1);
      d.normal_speed +=
          NormalSpeed(k, k.pads[pad].link, k.pads[pad].X_LF.translation(), n_G, d.s_grasp, at);
      ++d.points;
    }
    // start with the pads (and their grids) kBackOff outside their touch, each side
    gripper::KinematicsWorkspace workspace;
    const double gap = gripper::PadGapAt(k, d.s_grasp, &workspace);
    d.s_start = gripper::SolvePadGap(k, gap + 2.0 * (in.params.pad_depth + kBackOff), &workspace);
    drives.push_back(d);
    finger_of_drive->push_back(-1);
    return drives;
  }
  // hands: the finger of each planned contact
  const std::vector<Eigen::Isometry3d> X_RL =
      gripper::ComputeLinkPoses(tree, gripper::JointValuesFromActuated(tree, q_a));
  const Eigen::Isometry3d X_GO = in.X_OG.inverse();
  for (std::size_t f = 0; f < k.fingers.size(); ++f) {
    const gripper::KinematicFinger& finger = k.fingers[f];
    Drive d = make(finger.actuated);
    if (d.actuated.empty()) continue;
    auto at = [&](double s) {
      Eigen::VectorXd q = q_a;
      gripper::SetFingerAlongPath(k, static_cast<int>(f), s, &q);
      return q;
    };
    for (std::size_t c = 0; c < in.contacts.size() && c < in.contact_links.size(); ++c) {
      const int link = in.contact_links[c];
      if (std::find(finger.contact_links.begin(), finger.contact_links.end(), link) ==
          finger.contact_links.end()) {
        continue;
      }
      const Eigen::Vector3d p_L = (k.X_GR * X_RL[link]).inverse() * (X_GO * in.contacts[c].p_OC);
      d.normal_speed +=
          NormalSpeed(k, link, p_L, X_GO.linear() * in.contacts[c].n_C, d.s_grasp, at);
      ++d.points;
    }
    // a finger that touched nothing, or cannot push its contacts, stays put
    if (d.points == 0 || !(d.normal_speed > 0.0)) continue;
    d.s_start = std::max(0.0, d.s_grasp - kBackOff * d.points / d.normal_speed);
    drives.push_back(d);
    finger_of_drive->push_back(static_cast<int>(f));
  }
  return drives;
}

/// N m or N: a drive's lead torque, which does the work of the squeeze at every contact point
/// (a jaw's pads each press with it, a finger's contacts share it).
double DriveTorque(const gripper::KinematicGripper& k, const Drive& d, int lead, double squeeze,
                   bool jaw) {
  const double per_joint = d.normal_speed / std::abs(k.q_closed(lead) - k.q_open(lead));
  return squeeze * per_joint * (jaw ? 1.0 : 1.0 / d.points);
}

/// A pad face's grid of pad_grid x pad_grid small boxes, pad_depth thick, in its link's body.
void PadCells(std::ostringstream& bodies, const SceneInput& in, const gripper::PadFace& face,
              Scene* scene) {
  const ValidateParams& p = in.params;
  const int n = p.pad_grid;
  const Eigen::Vector3d cell(2.0 * face.half_size.x() / n, p.pad_depth,
                             2.0 * face.half_size.y() / n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Eigen::Isometry3d X_LB = face.X_LF;
      X_LB.translate(Eigen::Vector3d(-face.half_size.x() + (i + 0.5) * cell.x(), 0.5 * p.pad_depth,
                                     -face.half_size.y() + (j + 0.5) * cell.z()));
      PadCell(bodies, in, cell,
              "pos=\"" + Vec(X_LB.translation()) + "\" quat=\"" + Quat(X_LB.linear()) + "\"",
              scene);
    }
  }
}

/// A URDF gripper's couplings and motors: the simulated mimic joints by their multiplier and
/// offset, a hand's fingers synchronised once they touch (Scene::couplings, off at first), each
/// drive's other joints following its lead along the path, and a motor on each lead with its
/// squeeze torque (scene->ctrl).
void UrdfCouplings(const gripper::KinematicGripper& k, const std::vector<Drive>& drives,
                   const std::vector<char>& simulated, double squeeze, bool jaw,
                   std::ostringstream& equalities, std::ostringstream& motors, Scene* scene) {
  const gripper::KinematicTree& tree = k.tree();
  auto torque_of = [&](const Drive& d, int lead) { return DriveTorque(k, d, lead, squeeze, jaw); };
  // the couplings: mimics, and each drive's joints following its lead along the path
  const std::string stiff = "solref=\"0.004 1\" solimp=\"0.99 0.999 0.001 0.5 2\"";
  for (int j : tree.mimic_order) {
    if (!simulated[j]) continue;
    const gripper::JointMimic& m = *tree.joints[j].mimic;
    equalities << "    <joint joint1=\"" << JointName(j) << "\" joint2=\"" << JointName(m.index)
               << "\" polycoef=\"" << Num(m.offset) << " " << Num(m.multiplier) << " 0 0 0\" "
               << stiff << "/>\n";
  }
  // a hand's fingers: coupled to the first one's lead once they all touch, at the ratio that
  // moves their contacts at the same normal speed (so the squeeze can shift between them)
  for (std::size_t i = 1; !jaw && i < drives.size(); ++i) {
    const int lead0 = drives[0].actuated.front(), lead = drives[i].actuated.front();
    const double v0 = drives[0].normal_speed / drives[0].points;
    const double v = drives[i].normal_speed / drives[i].points;
    const double ratio =
        (k.q_closed(lead) - k.q_open(lead)) / (k.q_closed(lead0) - k.q_open(lead0)) * (v0 / v);
    Scene::Coupling c;
    c.equality = "sync" + std::to_string(i);
    c.joint1 = JointName(tree.actuated[lead]);
    c.joint2 = JointName(tree.actuated[lead0]);
    c.ratio = ratio;
    equalities << "    <joint name=\"" << c.equality << "\" joint1=\"" << c.joint1 << "\" joint2=\""
               << c.joint2 << "\" polycoef=\"0 " << Num(ratio) << " 0 0 0\" active=\"false\" "
               << stiff << "/>\n";
    scene->couplings.push_back(c);
  }
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const Drive& d = drives[i];
    const int lead = d.actuated.front();
    for (std::size_t c = 1; c < d.actuated.size(); ++c) {
      const int a = d.actuated[c];
      const double ratio = (k.q_closed(a) - k.q_open(a)) / (k.q_closed(lead) - k.q_open(lead));
      equalities << "    <joint joint1=\"" << JointName(tree.actuated[a]) << "\" joint2=\""
                 << JointName(tree.actuated[lead]) << "\" polycoef=\""
                 << Num(k.q_open(a) - ratio * k.q_open(lead)) << " " << Num(ratio) << " 0 0 0\" "
                 << stiff << "/>\n";
    }
    const double sign = k.q_closed(lead) > k.q_open(lead) ? 1.0 : -1.0;
    motors << "    <motor name=\"" << JointName(tree.actuated[lead]) << "\" joint=\""
           << JointName(tree.actuated[lead]) << "\"/>\n";
    scene->ctrl.push_back(sign * torque_of(d, lead));
  }
}

/// A URDF gripper as its links and joints: the root link fixed on the palm, every other link a
/// body at its joint; the joints that close (the drives' and the mimic joints following them)
/// simulated, the others fixed at the grasp's values. The drives' lead joints get the motors
/// (ctrl: the squeeze through the contact points' normal speed), the other drive joints follow
/// them by equality, mimic joints by their multiplier and offset. A jaw's pads get a grid of
/// small boxes on their faces. Writes the palm's bodies, the assets, the equalities and the
/// motors, and fills `scene`'s ctrl, start values and fingers.
void UrdfGripper(const SceneInput& in, std::ostringstream& bodies, std::ostringstream& assets,
                 std::ostringstream& equalities, std::ostringstream& motors, Scene* scene) {
  const gripper::KinematicGripper& k = *in.gripper.kinematic;
  const gripper::KinematicTree& tree = k.tree();
  const ValidateParams& p = in.params;
  const bool jaw = in.gripper.kind == gripper::GripperKind::kParallelJaw;
  std::vector<int> finger_of_drive;
  const std::vector<Drive> drives = UrdfDrives(in, &finger_of_drive);

  // the start: the plan's joints, each drive backed off along its path
  Eigen::VectorXd q_a = ActuatedOf(tree, in.q);
  if (jaw && !drives.empty()) q_a = gripper::ActuatedAlongPath(k, drives[0].s_start);
  for (std::size_t i = 0; i < drives.size(); ++i) {
    if (!jaw) gripper::SetFingerAlongPath(k, finger_of_drive[i], drives[i].s_start, &q_a);
  }
  const Eigen::VectorXd q = gripper::JointValuesFromActuated(tree, q_a);
  std::vector<char> simulated(tree.num_joints(), 0);
  for (const Drive& d : drives) {
    for (int a : d.actuated) simulated[tree.actuated[a]] = 1;
  }
  for (int j : tree.mimic_order) simulated[j] = simulated[tree.joints[j].mimic->index];

  // the bodies, each link after its parent: a stack of open bodies
  const std::vector<Eigen::Isometry3d> X_RL = gripper::ComputeLinkPoses(tree, q);
  std::vector<gripper::CollisionShape> shapes;
  gripper::PoseCollisionShapes(k.collision, X_RL, k.X_GR, &shapes);
  std::vector<std::vector<int>> children(tree.num_links());
  for (int j = 0; j < tree.num_joints(); ++j) children[tree.joints[j].parent].push_back(j);
  auto torque_of = [&](const Drive& d, int lead) {
    return DriveTorque(k, d, lead, in.squeeze, jaw);
  };
  int meshes = 0;
  const double damping_scale = 1.0 / p.finger_speed;
  std::function<void(int, const Eigen::Isometry3d&, int)> emit = [&](int link,
                                                                     const Eigen::Isometry3d& X_PB,
                                                                     int joint) {
    bodies << "      <body name=\"" << LinkBody(link) << "\" pos=\"" << Vec(X_PB.translation())
           << "\" quat=\"" << Quat(X_PB.linear()) << "\">\n";
    if (joint >= 0) {
      const gripper::Joint& J = tree.joints[joint];
      bodies << "        <joint name=\"" << JointName(joint) << "\" type=\""
             << (J.type == gripper::JointType::kPrismatic ? "slide" : "hinge") << "\" axis=\""
             << Vec(J.axis_J) << "\"";
      for (const Drive& d : drives) {
        const int lead = d.actuated.front();
        if (tree.actuated[lead] != joint) continue;
        // the path's ends bound the lead; its damping sets the closing speed finger_speed
        const double lo = std::min(k.q_open(lead), k.q_closed(lead));
        const double hi = std::max(k.q_open(lead), k.q_closed(lead));
        const double per_joint = d.normal_speed / std::abs(k.q_closed(lead) - k.q_open(lead));
        bodies << " limited=\"true\" range=\"" << Num(lo) << " " << Num(hi) << "\" damping=\""
               << Num(torque_of(d, lead) * per_joint / d.points * damping_scale) << "\"";
      }
      bodies << "/>\n";
    }
    bodies << "        <inertial pos=\"0 0 0\" mass=\"" << Num(kFingerMass)
           << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n";
    // the link's collision shapes, in its body frame
    const Eigen::Isometry3d X_LG = (k.X_GR * X_RL[link]).inverse();
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (k.collision.shapes[i].link != link) continue;
      gripper::CollisionShape shape = shapes[i];
      shape.X_GS = X_LG * shape.X_GS;
      // a hand's shapes touch in one point each, as the planner's contacts on them are
      ShapeGeom(bodies, assets, &meshes, shape, k.is_contact_link[link] ? "pad" : "hand");
    }
    for (int pad = 0; jaw && pad < 2; ++pad) {
      if (k.pads[pad].link == link) PadCells(bodies, in, k.pads[pad], scene);
    }
    for (int c : children[link]) {
      const gripper::Joint& J = tree.joints[c];
      // a simulated joint's body sits at the joint's zero, the others at their value
      const Eigen::Isometry3d X_PC = simulated[c] ? J.X_PJ : J.X_PJ * gripper::JointMotion(J, q(c));
      emit(J.child, X_PC, simulated[c] ? c : -1);
    }
    bodies << "      </body>\n";
  };
  emit(tree.root, k.X_GR, -1);

  UrdfCouplings(k, drives, simulated, in.squeeze, jaw, equalities, motors, scene);
  for (int j = 0; j < tree.num_joints(); ++j) {
    if (simulated[j]) scene->start.emplace_back(JointName(j), q(j));
  }
  // the fingers whose touch the settling checks: a jaw's pads, a hand's closing fingers
  if (jaw) {
    for (int pad = 0; pad < 2; ++pad) {
      scene->finger_bodies.push_back({LinkBody(k.pads[pad].link)});
      scene->finger_closes.push_back(1);
    }
  } else {
    for (std::size_t f = 0; f < k.fingers.size(); ++f) {
      std::vector<std::string> names;
      for (int l : k.fingers[f].contact_links) names.push_back(LinkBody(l));
      scene->finger_bodies.push_back(names);
      scene->finger_closes.push_back(std::find(finger_of_drive.begin(), finger_of_drive.end(),
                                               static_cast<int>(f)) != finger_of_drive.end());
    }
  }
}

}  // namespace

int ClosingFingers(const gripper::KinematicGripper& gripper,
                   const std::vector<int>& contact_links) {
  int count = 0;
  for (const gripper::KinematicFinger& finger : gripper.fingers) {
    const bool touches = std::any_of(contact_links.begin(), contact_links.end(), [&](int link) {
      return std::find(finger.contact_links.begin(), finger.contact_links.end(), link) !=
             finger.contact_links.end();
    });
    count += touches ? 1 : 0;
  }
  return count;
}

bool FingerMoves(const gripper::FingerParams& finger, const Eigen::Vector3d& p_GTip) {
  return (finger.p_GClosed - p_GTip).norm() > 1e-9;
}

RigidInertia ComputeRigidInertia(const geometry::TriangleMesh& mesh, double density, double mass) {
  // signed tetrahedra from the origin: volume, first and second moments
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d shift = mesh.vertices.colwise().mean().transpose();
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose() - shift;
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose() - shift;
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose() - shift;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    const Eigen::Vector3d s = a + b + c;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(volume > 0.0)) {
    throw std::invalid_argument("the object encloses no volume (" + Num(volume) +
                                " m^3): it cannot be simulated as a solid");
  }
  RigidInertia r;
  r.volume = volume;
  const Eigen::Vector3d centre = first / volume;
  const double rho = mass > 0.0 ? mass / volume : density;
  r.mass = rho * volume;
  r.p_OCm = centre + shift;
  // second moment about the centre of mass, then the inertia tensor
  const Eigen::Matrix3d C = rho * (second - volume * centre * centre.transpose());
  r.I_Cm = C.trace() * Eigen::Matrix3d::Identity() - C;
  return r;
}

/// The model's head: compiler, options and the contact defaults. Contacts other than the pad
/// elements: solref time constant contact_time, critical damping; solimp from 0.99 at contact to
/// 0.999 at 1 mm penetration. The pad elements: constant impedance kPadImpedance, a direct
/// solref set after compiling (the Winkler springs). Elliptic cones and a high impratio against
/// creep (docs/simulation-model.md).
void SceneHeader(std::ostringstream& out, const ValidateParams& p) {
  const std::string d = Num(kPadImpedance);
  out << "<mujoco model=\"grasp_validate\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n"
      << "  <option timestep=\"" << Num(p.timestep)
      << "\" gravity=\"0 0 0\" cone=\"elliptic\" impratio=\"" << Num(kImpRatio)
      << "\" iterations=\"50\" tolerance=\"1e-8\" noslip_iterations=\"0\"/>\n"
      << "  <size nconmax=\"500\" njmax=\"3000\"/>\n"
      << "  <default>\n"
      << "    <geom solref=\"" << Num(p.contact_time)
      << " 1\" solimp=\"0.99 0.999 0.001 0.5 2\" condim=\"3\" friction=\"" << Num(p.mu)
      << " 0 0\"/>\n"
      << "    <default class=\"object\"><geom contype=\"1\" conaffinity=\"2\"/></default>\n"
      << "    <default class=\"pad\"><geom contype=\"2\" conaffinity=\"1\"/></default>\n"
      << "    <default class=\"hand\"><geom contype=\"2\" conaffinity=\"1\"/></default>\n"
      << "    <default class=\"" << kObstacleClass
      << "\"><geom contype=\"4\" conaffinity=\"3\"/></default>\n"
      << "    <default class=\"padcell\"><geom contype=\"2\" conaffinity=\"1\" priority=\"1\" "
         "condim=\"4\" solref=\"-1 -1\" solimp=\""
      << d << " " << d << " 0.001 0.5 2\"/></default>\n"
      << "  </default>\n";
}

/// The object: a free body whose frame is O, with its inertia and its convex pieces.
void ObjectBody(std::ostringstream& out, const SceneInput& in) {
  const RigidInertia& m = in.inertia;
  out << "    <body name=\"" << kObjectBody << "\">\n"
      << "      <freejoint name=\"object\"/>\n"
      << "      <inertial pos=\"" << Vec(m.p_OCm) << "\" mass=\"" << Num(m.mass)
      << "\" fullinertia=\"" << Num(m.I_Cm(0, 0)) << " " << Num(m.I_Cm(1, 1)) << " "
      << Num(m.I_Cm(2, 2)) << " " << Num(m.I_Cm(0, 1)) << " " << Num(m.I_Cm(0, 2)) << " "
      << Num(m.I_Cm(1, 2)) << "\"/>\n";
  for (std::size_t k = 0; k < in.parts.size(); ++k) {
    out << "      <geom class=\"object\" type=\"mesh\" mesh=\"part" << k << "\"/>\n";
  }
  out << "    </body>\n";
}

Scene BuildScene(const SceneInput& in) {
  Scene scene;
  const ValidateParams& p = in.params;
  const gripper::ParallelJawParams& jaw = in.gripper.jaw;
  std::ostringstream out;
  SceneHeader(out, p);

  // the object's pieces as meshes of points (MuJoCo takes their convex hulls)
  out << "  <asset>\n";
  for (std::size_t k = 0; k < in.parts.size(); ++k) {
    out << "    <mesh name=\"part" << k << "\" vertex=\"";
    for (int i = 0; i < in.parts[k].rows(); ++i) {
      out << (i ? " " : "") << Vec(in.parts[k].row(i).transpose());
    }
    out << "\"/>\n";
  }
  // a URDF gripper's link meshes join the assets
  std::ostringstream urdf_bodies, urdf_equalities, urdf_motors;
  const bool urdf = in.gripper.kinematic != nullptr;
  if (urdf) UrdfGripper(in, urdf_bodies, out, urdf_equalities, urdf_motors, &scene);
  const bool hand = in.gripper.kind == gripper::GripperKind::kMultiFinger;
  if (!urdf && !hand) JawMeshAssets(out, in);
  SurroundingsAssets(out, in);
  out << "  </asset>\n  <worldbody>\n";
  SurroundingsGeoms(out, in);

  // the object: a free body whose frame is O
  ObjectBody(out, in);

  // the hand: a mocap target and the palm welded to it, both at X_OG
  const std::string pose =
      "pos=\"" + Vec(in.X_OG.translation()) + "\" quat=\"" + Quat(in.X_OG.linear()) + "\"";
  out << "    <body name=\"" << kTargetBody << "\" mocap=\"true\" " << pose << "/>\n"
      << "    <body name=\"" << kPalmBody << "\" " << pose << ">\n"
      << "      <freejoint name=\"palm\"/>\n";
  const double tip_z = 0.5 * jaw.pad_height;
  const double palm_z =
      hand ? -in.gripper.hand.palm_offset : tip_z - jaw.finger_length - 0.5 * jaw.palm_size.z();
  out << "      <inertial pos=\"0 0 " << Num(palm_z) << "\" mass=\"" << Num(kPalmMass)
      << "\" diaginertia=\"0.01 0.01 0.01\"/>\n";
  if (!urdf && !hand && !jaw.meshes.empty()) {
    for (std::size_t i = 0; i < jaw.meshes.size(); ++i) {
      if (jaw.meshes[i].part != gripper::JawPart::kPalm) continue;
      out << "      <geom class=\"hand\" type=\"mesh\" mesh=\"jaw" << i << "\"/>\n";
    }
  } else if (!urdf) {
    Box(out, hand ? in.gripper.hand.palm_size : jaw.palm_size, Eigen::Vector3d(0.0, 0.0, palm_z),
        "hand");
  }
  std::vector<std::string> moving;
  if (urdf) {
    out << urdf_bodies.str();
  } else if (hand) {
    // fingertips only: the planner's link capsules stretch with the finger, a rigid body cannot
    for (std::size_t i = 0; i < in.gripper.hand.fingers.size(); ++i) {
      Fingertip(out, in, static_cast<int>(i));
      const std::string name = kFingerPrefix + std::to_string(i);
      const bool moves = FingerMoves(in.gripper.hand.fingers[i], in.p_GTips[i]);
      if (moves) moving.push_back(name);
      scene.finger_bodies.push_back({name});
      scene.finger_closes.push_back(moves);
    }
  } else {
    Finger(out, in, +1, kLeftBody, &scene);
    Finger(out, in, -1, kRightBody, &scene);
    moving = {kLeftBody, kRightBody};
    scene.finger_bodies = {{kLeftBody}, {kRightBody}};
    scene.finger_closes = {1, 1};
  }
  out << "    </body>\n  </worldbody>\n";

  // the weld holding the palm at the target; the moving fingers coupled (one closing
  // parameter, as the Panda's two fingers are), so that a push shifts the squeeze between them
  // while their sum stays constant; a motor per finger
  const std::string stiff = "solref=\"0.004 1\" solimp=\"0.99 0.999 0.001 0.5 2\"";
  // the object held where it is while the fingers close (the support it rests on), released
  // once they touch
  out << "  <equality>\n    <weld body1=\"" << kPalmBody << "\" body2=\"" << kTargetBody << "\" "
      << stiff << "/>\n    <weld name=\"" << kHoldWeld << "\" body1=\"" << kObjectBody << "\" "
      << stiff << "/>\n";
  for (std::size_t i = 1; i < moving.size(); ++i) {
    out << "    <joint joint1=\"" << moving[0] << "\" joint2=\"" << moving[i]
        << "\" polycoef=\"0 1 0 0 0\" " << stiff << "/>\n";
  }
  out << urdf_equalities.str() << "  </equality>\n  <actuator>\n";
  // built-in fingers: jaw joints open along +-y_G, hand joints close along their paths
  for (const std::string& joint : moving) {
    out << "    <motor name=\"" << joint << "\" joint=\"" << joint << "\"/>\n";
    scene.ctrl.push_back(hand ? in.squeeze : -in.squeeze);
  }
  out << urdf_motors.str() << "  </actuator>\n</mujoco>\n";
  scene.mjcf = out.str();
  return scene;
}

std::string BuildSceneMjcf(const SceneInput& input) { return BuildScene(input).mjcf; }

}  // namespace grasp::validate
