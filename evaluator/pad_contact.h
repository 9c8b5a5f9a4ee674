#pragma once
/// @file
/// Compliant pad contacts (docs/contact-model.md): where a pad presses on the object, its
/// elastomer layer is an elastic (Winkler) foundation, so the pressure at each element of the
/// patch is the foundation modulus times the local indentation. The patch's friction limit,
/// force and torsion together, is linearised into wrench generators for the UGWS, the way a
/// soft finger's limit surface is sampled: each generator is the wrench of the whole patch
/// sliding with one rigid twist, every element's friction at its limit against its own slip.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "evaluator/contact.h"
#include "geometry/types.h"

namespace grasp::evaluator {

/// Generators per patch for `edges` friction-pyramid edges: `edges` translations, ceil(edges / 2)
/// twists turning each way about centres one patch radius off, the two pure spins, and `edges`
/// pressure-centre shifts (8 edges: 26).
int PatchGeneratorCount(int edges);

/// The wrench generators of one patch, rows [f ; (p_OC - p_OR) x f], f the patch's total
/// contact force in O for a normal force of 1 (the elements' shares) sliding with one twist:
/// f = sum_i share_i (n_i + mu s_i), s_i the unit slip direction at element i in its tangent
/// plane (zero at the twist's centre). Every generator is a wrench the patch can exert, so
/// their hull lies inside its limit set, as the inscribed pyramid lies inside a point's cone.
/// The twists are about the share-weighted centre, in the plane of the mean normal, their
/// spin scaled by the patch's radius of gyration; the first tangent is the first element's
/// t_C (ComputeContactTangents when it has none).
/// The last `edges` rows shift the pressure centre: a compliant pad tilted on the object loads
/// one edge more, up to the whole normal force on the elements farthest along u (u the
/// translations' directions), so the patch resists a moment about its in-plane axes of up to
/// N times the distance to that edge (the rigid limit; a thin layer of the default stiffness
/// concentrates within a millimetre or two of it). These rows carry no friction: a hull point
/// mixing them with the rows above keeps every element's friction within mu times its load.
/// @pre `elements` non-empty, shares positive and summing to 1; mu >= 0; edges >= 3.
Wrenches ComputePatchGenerators(const std::vector<Contact>& elements, double mu, int edges,
                                const Eigen::Vector3d& p_OR);

/// An elastic foundation pressed by a rigid flat indenter: element i starts `gap[i]` (m) from
/// the indenter and has area `area[i]` (m^2).
struct FoundationRequest {
  std::vector<double> gap;
  std::vector<double> area;
  double stiffness = 1e9;  ///< Pa/m, the foundation modulus (PadMaterial::foundation())
  double load = 1.0;       ///< N, the normal force pressing
};

/// Where the indenter stops and what each element carries.
struct FoundationResult {
  double approach = 0.0;      ///< m, indenter travel beyond the first touch (gap 0)
  std::vector<double> force;  ///< N per element: stiffness x area x max(approach - gap, 0)
};

/// Solves sum_i stiffness area_i max(approach - gap_i, 0) = load exactly (the sum is piecewise
/// linear in the approach).
/// @pre gap and area of equal non-zero size, areas > 0 with a positive sum, stiffness > 0,
///      load > 0, every value finite.
FoundationResult SolveFoundation(const FoundationRequest& request);

/// One pad of a parallel jaw pressing the object: its elements' points and inward normals on
/// the object (O), gaps to the pad along its push direction and areas.
struct JawPad {
  std::vector<Eigen::Vector3d> p_OC;
  std::vector<Eigen::Vector3d> n_C;
  std::vector<double> gap;                         ///< m
  std::vector<double> area;                        ///< m^2
  Eigen::Vector3d e_O = Eigen::Vector3d::UnitY();  ///< unit direction the pad pushes, in O
};

/// How the object settles between the two pads of a jaw.
struct JawPress {
  std::array<std::vector<double>, 2> force;        ///< N per element of each pad
  Eigen::Vector3d tilt = Eigen::Vector3d::Zero();  ///< rad, small rotation of the object, in O
  double tilt_angle = 0.0;                         ///< rad, |tilt|
  bool balanced = false;  ///< the squeeze's moment about the axes across the jaw vanishes
};

/// Presses both pads with `load` each (the jaw's fingers apply equal and opposite forces) and
/// lets the object turn about the axes perpendicular to the closing direction until the two
/// pads' pressure moments balance (each element's gap shifts by n.(tilt x r) / n.e as the
/// surface turns, Newton's method on the moment). An object held off the pads' common normal
/// line turns into the grasp; a large turn means the squeeze itself moves the object.
/// @pre each pad as SolveFoundation's request; the pads push in opposite directions.
JawPress PressJaw(const std::array<JawPad, 2>& pads, double stiffness, double load);

}  // namespace grasp::evaluator
