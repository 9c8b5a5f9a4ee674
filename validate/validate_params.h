#pragma once
/// @file
/// The parameters of a physics validation run (grasp validate), each field listed once with
/// its key, help, unit and range (ValidateParams::Serialize).

#include "common/param_field.h"
#include "evaluator/pad_material.h"

namespace grasp::validate {

/// Everything a validation run needs besides the object, the gripper and the grasps. Lengths
/// in m, forces in N, times in s, angles in degrees.
struct ValidateParams {
  double density = 500.0;  ///< kg/m^3, object mass = volume x density (unless mass > 0)
  double mass = 0.0;       ///< kg; > 0 overrides density
  /// N, total grip normal force; 0 = the gripper's grip_force (the built-in hands have none).
  double grip_force = 0.0;
  double mu = 0.3;   ///< Coulomb friction between object and pads (the plan's mu by default)
  /// The pads' elastomer layer: each pad element is a spring of foundation() x its area
  /// (docs/simulation-model.md).
  evaluator::PadMaterial pad;
  int pad_grid = 6;  ///< a pad is pad_grid x pad_grid small boxes tiling it
  double pad_depth = 0.001;       ///< m, thickness of the pad boxes in front of the finger
  double timestep = 0.0005;       ///< s, MuJoCo integration step
  double contact_time = 0.004;    ///< s, solref time constant of the contacts that are not pads
  double finger_speed = 0.05;     ///< m/s, closing speed (joint damping = squeeze / speed)
  double settle_time = 1.0;       ///< s, close and settle without gravity
  double lift_height = 0.10;      ///< m, hold: lift along +z of the world (the object frame O)
  double lift_time = 0.5;         ///< s
  double shake_amplitude = 0.02;  ///< m, hold: linear shake amplitude along x, y and z
  double shake_angle = 10.0;      ///< deg, hold: angular shake about x_G, y_G, z_G
  double shake_frequency = 2.0;   ///< Hz, hold: every shake oscillation
  int shake_cycles = 2;           ///< oscillations per axis (3 linear then 3 angular axes)
  double hold_distance = 0.02;    ///< m, hold succeeds when the object moved less than this ...
  double hold_angle = 15.0;       ///< deg, ... and turned less than this in the hand
  double push_rate = 10.0;        ///< N/s, disturbance force ramp from 0
  /// The push stops (no slip) at this many grip forces (S <= sqrt(1 + mu^2) predicts slip far
  /// below it).
  double max_push = 3.0;
  double push_hold = 0.3;  ///< s, each constant push of the bisection is held this long
  int push_bisections = 6;  ///< halvings of the bracket [0, ramp's slip force]
  double slip_distance = 0.002;  ///< m, slip: the object moved more than this ...
  double slip_angle = 3.0;       ///< deg, ... or turned more than this in the hand
  int threads = 0;               ///< OpenMP threads; 0 = every core

  /// The fields, in the order of the `params` block (common/param_field.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("density", "Object density; its mass is its volume times this")
                 .In(Range::Between(1.0, 100000.0))
                 .Unit("kg/m^3")
                 .Placeholder("RHO"),
             &density);
    a->Visit(FieldInfo("mass",
                       "Object mass, replacing volume times density; 0 = the plan's mass when it "
                       "ranked with one (the disturbance trial then pushes under gravity), else "
                       "--density")
                 .In(Range::Between(0.0, 1000.0))
                 .Unit("kg")
                 .Placeholder("KG"),
             &mass);
    a->Visit(FieldInfo("grip_force",
                       "Total grip normal force the gripper applies (a jaw's two fingers each "
                       "squeeze half of it); 0 = the gripper's grip_force")
                 .In(Range::Between(0.0, 10000.0))
                 .Unit("N")
                 .Placeholder("N"),
             &grip_force);
    a->Visit(FieldInfo("mu",
                       "Friction coefficient between the object and the gripper; when not "
                       "given, the plan's mu (the plan default is 0.3)")
                 .In(Range::Between(0.0, 10.0))
                 .Placeholder("X"),
             &mu);
    pad.Serialize(a);
    a->Visit(FieldInfo("pad_grid",
                       "Each pad is N x N small boxes tiling it, each a spring of the pad "
                       "layer's stiffness times its area (MuJoCo gives one contact per pair of "
                       "convex geoms, so the grid resolves the patch and its pressure)")
                 .In(Range::Between(1, 20))
                 .Placeholder("N"),
             &pad_grid);
    a->Visit(FieldInfo("pad_depth", "Thickness of the pad boxes in front of the finger")
                 .In(Range::Between(0.0001, 0.01))
                 .Unit("m")
                 .Placeholder("M"),
             &pad_depth);
    a->Visit(FieldInfo("timestep", "MuJoCo time step")
                 .In(Range::Between(1e-5, 0.005))
                 .Unit("s")
                 .Placeholder("S"),
             &timestep);
    a->Visit(FieldInfo("contact_time",
                       "Stiffness of the contacts other than the pad elements (fingertips, "
                       "finger bodies): the time constant of MuJoCo's solref (at least twice "
                       "the time step)")
                 .In(Range::Between(1e-5, 0.1))
                 .Unit("s")
                 .Placeholder("S"),
             &contact_time);
    a->Visit(FieldInfo("finger_speed", "Closing speed of the fingers before they touch")
                 .In(Range::Between(0.001, 1.0))
                 .Unit("m/s")
                 .Placeholder("V"),
             &finger_speed);
    a->Visit(FieldInfo("settle_time", "Trial 1: close and settle without gravity for this long")
                 .In(Range::Between(0.01, 10.0))
                 .Unit("s")
                 .Placeholder("S"),
             &settle_time);
    a->Visit(FieldInfo("lift_height", "Hold trial: lift the hand this far up (+z of O)")
                 .In(Range::Between(0.0, 1.0))
                 .Unit("m")
                 .Placeholder("M"),
             &lift_height);
    a->Visit(FieldInfo("lift_time", "Hold trial: duration of the lift")
                 .In(Range::Between(0.01, 10.0))
                 .Unit("s")
                 .Placeholder("S"),
             &lift_time);
    a->Visit(FieldInfo("shake_amplitude", "Hold trial: linear shake amplitude along x, y, z of O")
                 .In(Range::Between(0.0, 0.2))
                 .Unit("m")
                 .Placeholder("M"),
             &shake_amplitude);
    a->Visit(FieldInfo("shake_angle", "Hold trial: angular shake amplitude about x_G, y_G, z_G")
                 .In(Range::Between(0.0, 90.0))
                 .Unit("deg")
                 .Placeholder("DEG"),
             &shake_angle);
    a->Visit(FieldInfo("shake_frequency", "Hold trial: frequency of every shake oscillation")
                 .In(Range::Between(0.1, 20.0))
                 .Unit("Hz")
                 .Placeholder("HZ"),
             &shake_frequency);
    a->Visit(FieldInfo("shake_cycles", "Hold trial: oscillations per axis")
                 .In(Range::Between(0, 20))
                 .Placeholder("N"),
             &shake_cycles);
    a->Visit(FieldInfo("hold_distance",
                       "Hold succeeds when the object's centroid moved less than this in the hand")
                 .In(Range::Above(0.0))
                 .Unit("m")
                 .Placeholder("M"),
             &hold_distance);
    a->Visit(FieldInfo("hold_angle", "... and the object turned less than this in the hand")
                 .In(Range::Between(0.0, 180.0))
                 .Unit("deg")
                 .Placeholder("DEG"),
             &hold_angle);
    a->Visit(FieldInfo("push_rate", "Disturbance trial: the push grows from 0 at this rate")
                 .In(Range::Between(0.01, 10000.0))
                 .Unit("N/s")
                 .Placeholder("R"),
             &push_rate);
    a->Visit(FieldInfo("max_push", "Disturbance trial: stop without slip at this many grip forces")
                 .In(Range::Between(0.01, 100.0))
                 .Placeholder("X"),
             &max_push);
    a->Visit(FieldInfo("push_hold",
                       "Disturbance trial: after the ramp slips, the breaking force is bisected "
                       "with constant pushes, each held this long (it holds when the object "
                       "does not slip)")
                 .In(Range::Between(0.01, 10.0))
                 .Unit("s")
                 .Placeholder("S"),
             &push_hold);
    a->Visit(FieldInfo("push_bisections",
                       "Disturbance trial: halvings of [0, the ramp's slip force] (0: the ramp's "
                       "force, which overshoots)")
                 .In(Range::Between(0, 20))
                 .Placeholder("N"),
             &push_bisections);
    a->Visit(FieldInfo("slip_distance",
                       "Disturbance trial: slip when the object's centroid moved more than this "
                       "in the hand")
                 .In(Range::Above(0.0))
                 .Unit("m")
                 .Placeholder("M"),
             &slip_distance);
    a->Visit(FieldInfo("slip_angle", "... or the object turned more than this in the hand")
                 .In(Range::Between(0.0, 180.0))
                 .Unit("deg")
                 .Placeholder("DEG"),
             &slip_angle);
    a->Visit(FieldInfo("threads",
                       "OpenMP threads (one MuJoCo model per grasp); 0 uses every core; the "
                       "results do not depend on it")
                 .In(Range::Between(0, 1024))
                 .Placeholder("N"),
             &threads);
  }
};

/// Checks every field against its range (ValidateFields) and contact_time >= 2 timestep.
/// @throws std::invalid_argument naming the field.
void ValidateValidateParams(const ValidateParams& params);

}  // namespace grasp::validate
