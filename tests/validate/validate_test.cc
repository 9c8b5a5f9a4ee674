// Physics tests of grasp validation: real MuJoCo runs on the repository's box, checked against
// friction analysis and against themselves (determinism), not against recorded outputs.

#include "validate/validate.h"

#include <catch2/catch.hpp>

#include "evaluator/evaluate.h"
#include "gripper/kinematic_gripper.h"
#include "io/gripper_yaml.h"
#include "io/io_test_common.h"
#include "io/object_loader.h"
#include "io/urdf_fixtures.h"
#include "planner/antipodal_sampler.h"
#include "planner/plan.h"
#include "planner/plan_params.h"
#include "planner/planner_model.h"
#include "test_common.h"

namespace {

using grasp::validate::GraspValidation;
using grasp::validate::SimGrasp;
using grasp::validate::SimObject;
using grasp::validate::ValidateParams;
using grasp::validate::ValidateRequest;
using grasp::validate::ValidateResult;

/// Agreement of the measured breaking force with mu x grip force (bisected with held pushes:
/// the pad-contact tests' 3 %).
constexpr double kForceTol = 0.03;

/// The paper's 2 x 2 x 5 box, read in centimetres: 20 x 20 x 50 mm, 10 g at 500 kg/m^3.
grasp::io::LoadedObject PaperBox() {
  grasp::io::ObjectLoadParams load;
  load.meters = true;
  load.units = grasp::io::LengthUnit::kCentimeters;
  return grasp::io::LoadObject(grasp::testing::SourceFile("data/box_2x2x5.obj"), load);
}

/// The largest push (in grip forces) along u at the object's centroid that `contacts` resist by
/// the evaluator: the largest lambda whose offset wrench lambda [u; 0] is still resistible
/// (Evaluate's offset_resistible, bisected to 1e-12).
double ResistedAtCentroid(const grasp::evaluator::ObjectModel& model,
                          const std::vector<grasp::evaluator::Contact>& contacts,
                          const Eigen::Vector3d& u, double mu) {
  grasp::evaluator::EvalRequest request;
  request.contacts = contacts;
  request.params.friction.mu = mu;
  request.params.compute_surface = false;
  request.params.compute_exact = false;
  request.params.compute_volume = false;
  request.params.compute_gws_volume = false;
  grasp::evaluator::EvalWorkspace workspace;
  double held = 0.0, broken = 2.0;  // S <= sqrt(1 + mu^2) < 2 for mu < 1.7
  while (broken - held > 1e-12) {
    const double lambda = 0.5 * (held + broken);
    request.params.offset_wrench.head<3>() = lambda * u;
    const auto result = grasp::evaluator::Evaluate(model, workspace, request);
    (result.offset_resistible ? held : broken) = lambda;
  }
  return held;
}

/// The Panda from above (approach -z_O), closing along x_O across the box's x faces, the pads
/// centred on the box's centre: two flat pad contacts. Its prediction is the evaluator's push
/// along the pads' tangent y_O at the centre, on the pads' contacts (planner::ClosePads).
SimGrasp TopGrasp(double mu = 0.3) {
  SimGrasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();   // x_G
  R.col(1) = Eigen::Vector3d::UnitX();   // y_G: the closing axis
  R.col(2) = -Eigen::Vector3d::UnitZ();  // z_G: the approach
  g.X_OG.linear() = R;
  g.opening = 0.04;
  const grasp::planner::PlannerModel model(PaperBox().model, grasp::gripper::MakePandaHand());
  const grasp::planner::PadClosing closing =
      grasp::planner::ClosePads(model, grasp::planner::AntipodalParams{}, mu, g.X_OG, g.opening);
  REQUIRE(closing.candidate);
  REQUIRE(closing.candidate->contacts.size() >= 4);
  g.min_radius =
      ResistedAtCentroid(model.object(), closing.candidate->contacts, Eigen::Vector3d::UnitY(), mu);
  g.worst_direction = Eigen::Vector3d::UnitY();
  g.p_OWorst = Eigen::Vector3d::Zero();
  g.has_worst = true;
  return g;
}

/// Short trials: one shake per axis.
ValidateParams QuickParams() {
  ValidateParams p;
  p.shake_cycles = 1;
  p.push_rate = 20.0;
  return p;
}

ValidateResult RunOne(const SimObject& object, const SimGrasp& grasp, const ValidateParams& p) {
  ValidateRequest request;
  request.object = &object;
  request.gripper = grasp::gripper::MakePandaHand();
  request.grasps = {grasp};
  request.params = p;
  return grasp::validate::Validate(request);
}

/// The shipped can in meters.
grasp::io::LoadedObject Can() {
  grasp::io::ObjectLoadParams load;
  load.meters = true;
  return grasp::io::LoadObject(grasp::testing::SourceFile("data/can.obj"), load);
}

/// Plans `object` with `gripper` (`samples` draws, the best `top`, one thread) and returns the
/// grasps as simulation inputs; `sim` gets the object's mesh.
std::vector<SimGrasp> PlannedSimGrasps(grasp::io::LoadedObject object,
                                       const grasp::gripper::Gripper& gripper, int samples, int top,
                                       SimObject* sim) {
  sim->mesh = object.model.mesh;
  const grasp::planner::PlannerModel model(std::move(object.model), gripper);
  grasp::planner::PlanRequest request;
  request.params.samples = samples;
  request.params.top = top;
  request.params.threads = 1;
  std::vector<SimGrasp> grasps;
  for (const grasp::planner::PlannedGrasp& g : grasp::planner::Plan(model, request).grasps) {
    grasps.push_back(grasp::validate::SimGraspFromPlanned(g, sim->mesh));
  }
  return grasps;
}

}  // namespace

TEST_CASE("Validate: the Panda holds the box across its faces, and the breaking force is mu x grip",
          "[validate][physics]") {
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  const ValidateResult result = RunOne(object, TopGrasp(), QuickParams());
  REQUIRE(result.validations.size() == 1);
  const GraspValidation& v = result.validations[0];
  INFO("status " << grasp::validate::ToString(v.status) << " " << v.message << ", hold "
                 << v.hold_distance << " m " << v.hold_angle << " deg, breaking "
                 << v.breaking_force.value_or(-1) << " N, penetration " << v.max_penetration);
  CHECK(v.status == grasp::validate::SimStatus::kOk);
  CHECK(result.collision == "convex_hull");
  CHECK(result.warnings.empty());
  CHECK(result.mass == Approx(0.01).epsilon(1e-9));
  CHECK(v.hold_success);
  CHECK(v.hand_lag < 0.005);         // the hand really went through the lift and shake
  CHECK(v.settle_distance < 0.001);  // the symmetric grasp settles where it was planned
  CHECK(v.settle_angle < 0.5);
  CHECK(v.settle_contacts >= 2 * 4);  // several points per flat pad
  CHECK(v.max_penetration < 0.001);
  // two pads squeezing with 35 N each: friction resists mu x 70 N along the pads, in the
  // simulation and by the evaluator on the pads' contacts
  const double analytic = 0.3 * 70.0;
  REQUIRE(v.breaking_force);
  CHECK(*v.breaking_force == Approx(analytic).epsilon(kForceTol));
  CHECK(v.predicted_force == Approx(analytic).epsilon(1e-6));
  REQUIRE(v.force_ratio);
  CHECK(*v.force_ratio == Approx(1.0).epsilon(kForceTol));
}

TEST_CASE("Validate: with almost no friction the box slips out under gravity",
          "[validate][physics]") {
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  ValidateParams p = QuickParams();
  p.mu = 0.001;  // friction 0.07 N against a weight of 0.098 N
  const SimGrasp grasp = TopGrasp(p.mu);
  CHECK(grasp.min_radius == Approx(p.mu).epsilon(1e-6));
  const GraspValidation v = RunOne(object, grasp, p).validations.at(0);
  CHECK(!v.hold_success);
  REQUIRE(v.breaking_force);
  CHECK(*v.breaking_force < 0.5);
}

TEST_CASE("Validate: without friction (not force closure) the box slips under the smallest push",
          "[validate][physics]") {
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  ValidateParams p = QuickParams();
  p.mu = 0.0;
  p.shake_cycles = 0;
  const SimGrasp grasp = TopGrasp(p.mu);
  CHECK(grasp.min_radius == 0.0);  // the evaluator: not force closure, nothing resisted
  const GraspValidation v = RunOne(object, grasp, p).validations.at(0);
  CHECK(!v.hold_success);
  REQUIRE(v.breaking_force);
  // the ramp's first steps: 2 mm of travel for a 10 g box under a 20 N/s ramp takes 18 ms
  CHECK(*v.breaking_force < 0.5);
  CHECK(!v.force_ratio);  // no positive prediction to divide by
}

TEST_CASE("Validate: the same request gives the same numbers, for any thread count",
          "[validate][physics]") {
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  ValidateParams p = QuickParams();
  p.shake_cycles = 0;
  SimGrasp a = TopGrasp();
  SimGrasp b = TopGrasp();
  b.rank = 1;
  b.X_OG.translation() = Eigen::Vector3d(0.0, 0.0, 0.01);
  ValidateRequest request;
  request.object = &object;
  request.gripper = grasp::gripper::MakePandaHand();
  request.grasps = {a, b};
  request.params = p;
  request.params.threads = 1;
  const ValidateResult one = grasp::validate::Validate(request);
  request.params.threads = 2;
  const ValidateResult two = grasp::validate::Validate(request);
  REQUIRE(one.validations.size() == 2);
  REQUIRE(two.validations.size() == 2);
  for (int i = 0; i < 2; ++i) {
    CHECK(one.validations[i].breaking_force == two.validations[i].breaking_force);
    CHECK(one.validations[i].hold_distance == two.validations[i].hold_distance);
    CHECK(one.validations[i].max_penetration == two.validations[i].max_penetration);
  }
}

TEST_CASE("Validate: planned Panda grasps of the box hold", "[validate][physics][plan]") {
  SimObject object;
  ValidateRequest request;
  request.grasps = PlannedSimGrasps(PaperBox(), grasp::gripper::MakePandaHand(), 40, 2, &object);
  REQUIRE(!request.grasps.empty());
  request.object = &object;
  request.gripper = grasp::gripper::MakePandaHand();
  request.params = QuickParams();
  const ValidateResult result = grasp::validate::Validate(request);
  for (const GraspValidation& v : result.validations) {
    INFO("rank " << v.rank << " " << grasp::validate::ToString(v.status) << ": hold "
                 << v.hold_distance << " m, breaking " << v.breaking_force.value_or(-1)
                 << " N, predicted " << v.predicted_force << " N");
    CHECK(v.status == grasp::validate::SimStatus::kOk);
    CHECK(v.hold_success);
    // a compliant pad on an edge presses in deeper than on a face, never through the layer
    CHECK(v.max_penetration < request.params.pad.thickness);
  }
  CHECK(result.hold_success_rate == 1.0);
}

TEST_CASE("Validate: bad parameters and grippers are rejected with the field named", "[validate]") {
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  ValidateParams p;
  p.density = -1;
  CHECK_THROWS_WITH(RunOne(object, TopGrasp(), p), Catch::StartsWith("density -1"));
  p = ValidateParams();
  p.contact_time = p.timestep;
  CHECK_THROWS_WITH(RunOne(object, TopGrasp(), p), Catch::Contains("twice the timestep"));
  ValidateRequest request;
  request.object = &object;
  request.gripper = grasp::gripper::MakeHand(3);
  CHECK_THROWS_WITH(grasp::validate::Validate(request), Catch::Contains("--grip-force"));
  // a URDF hand's grasp needs its joint vectors and the link of each contact
  grasp::io::testing::ScratchDir dir;
  dir.Write("hand.urdf", grasp::testing::HandUrdf());
  request.gripper = grasp::io::LoadGripper(dir.Write("hand.yaml", grasp::testing::HandYaml()));
  request.params.grip_force = 10.0;
  SimGrasp g;
  request.grasps = {g};
  CHECK_THROWS_WITH(grasp::validate::Validate(request), Catch::Contains("joint values"));
  const int joints = request.gripper.kinematic->tree().num_joints();
  g.q = g.q_open = Eigen::VectorXd::Zero(joints);
  g.contacts.resize(1);
  request.grasps = {g};
  CHECK_THROWS_WITH(grasp::validate::Validate(request), Catch::Contains("link of every contact"));
}

TEST_CASE("Validate: the trial length is bounded by its estimate, and longer trials are refused",
          "[validate][physics]") {
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  ValidateParams p = QuickParams();
  p.max_push = 0.2;  // below mu = 0.3 grip forces: the ramp runs to its end without slip
  const grasp::validate::TrialSteps steps = grasp::validate::EstimateTrialSteps(p, 70.0, 0.0);
  // by hand: 2 x 1 s settle + 0.5 s lift + 6 axes x 1 cycle / 2 Hz; 0.2 x 70 N / 20 N/s ramp
  // + 6 x (0.02 + 0.3) s bisection; at 0.5 ms steps
  CHECK(steps.hold == Approx((2.0 + 0.5 + 3.0) / 0.0005));
  CHECK(steps.push == Approx((0.7 + 6 * 0.32) / 0.0005));
  const ValidateResult result = RunOne(object, TopGrasp(), p);
  REQUIRE(result.validations.size() == 1);
  const GraspValidation& v = result.validations[0];
  REQUIRE(!v.breaking_force);
  // the simulated time: at most the estimate; at least it less the close (up to settle_time)
  // and the bisection, which a push without slip skips
  const double bound = (steps.hold + steps.push) * p.timestep;
  CHECK(v.sim_seconds <= bound + 1e-9);
  CHECK(v.sim_seconds >= bound - p.settle_time - 6 * 0.32 - 0.01);

  // 1,400,000,000 steps of push, or 120,000,000 of shaking: refused before any simulation
  p = ValidateParams();
  p.push_rate = 0.01;
  p.max_push = 100.0;
  CHECK_THROWS_WITH(RunOne(object, TopGrasp(), p), Catch::Contains("a push") &&
                                                       Catch::Contains("at most 1000000") &&
                                                       Catch::Contains("--push-rate"));
  p = ValidateParams();
  p.shake_cycles = 20;
  p.shake_frequency = 0.1;
  CHECK_THROWS_WITH(RunOne(object, TopGrasp(), p),
                    Catch::Contains("hold trial") && Catch::Contains("--shake-cycles"));
}

TEST_CASE("SpearmanCorrelation: monotone pairs are +-1, ties share ranks", "[validate]") {
  using grasp::validate::SpearmanCorrelation;
  CHECK(*SpearmanCorrelation({1, 2, 3, 4}, {10, 20, 30, 100}) == Approx(1.0));
  CHECK(*SpearmanCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  CHECK(!SpearmanCorrelation({1, 2}, {1, 2}));
  CHECK(!SpearmanCorrelation({1, 1, 1}, {1, 2, 3}));
  CHECK(*SpearmanCorrelation({1, 2, 2, 3}, {1, 2, 3, 4}) == Approx(0.9486832981).epsilon(1e-9));
}

TEST_CASE("Validate: a planned three-finger grasp of the can holds", "[validate][physics][hand]") {
  SimObject object;
  ValidateRequest request;
  request.grasps = PlannedSimGrasps(Can(), grasp::gripper::MakeHand(3), 100, 3, &object);
  REQUIRE(request.grasps.size() == 3);
  request.object = &object;
  request.gripper = grasp::gripper::MakeHand(3);
  request.params = QuickParams();
  request.params.grip_force = 20.0;
  const ValidateResult result = grasp::validate::Validate(request);
  REQUIRE(result.validations.size() == 3);
  int held = 0;
  for (const GraspValidation& v : result.validations) {
    INFO("rank " << v.rank << " " << grasp::validate::ToString(v.status) << ": hold "
                 << v.hold_distance << " m " << v.hold_angle << " deg, normal force "
                 << v.settle_normal_force << " N, breaking " << v.breaking_force.value_or(-1)
                 << " N, predicted " << v.predicted_force << " N");
    CHECK(v.status == grasp::validate::SimStatus::kOk);
    CHECK(v.max_penetration < 0.001);
    CHECK(v.settle_contacts >= 3);
    // the simulated squeeze: three fingertips closing radially press with the grip force
    // (measured 19.9 to 20.1 N)
    CHECK(v.settle_normal_force == Approx(20.0).epsilon(0.05));
    held += v.hold_success ? 1 : 0;
  }
  // most hold: ranks 1 and 2 (measured); rank 0 turns 15 degrees in the hand during the shake,
  // as three point contacts resist no torque about the line through two of them
  CHECK(held >= 2);
}

namespace {

/// The paper's box (in cm) held from above by four point-like fingertips (hand4) at the centres
/// of its side faces, (+-1, 0, 0) cm and (0, +-1, 0) cm, as in the paper's Fig. 5a.
struct FourContactBox {
  SimObject object;
  grasp::evaluator::EvalResult eval;
  SimGrasp grasp;
  std::vector<grasp::evaluator::Contact> contacts;
  grasp::gripper::Gripper hand = grasp::gripper::MakeHand(4);

  FourContactBox() {
    grasp::io::LoadedObject box = PaperBox();
    object.mesh = box.model.mesh;
    // x_G = x_O, y_G = -y_O, z_G = -z_O: fingertips i at angle 90 i degrees about z_G from x_G
    grasp.X_OG.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    const double reach = 0.01 + hand.hand.tip_radius + 0.002;  // face, tip radius, clearance
    for (const grasp::gripper::FingerParams& finger : hand.hand.fingers) {
      const Eigen::Vector3d u_G = finger.p_GOpen.normalized();
      grasp.p_GTips.push_back(reach * u_G);
      grasp::evaluator::Contact c;
      c.p_OC = grasp.X_OG.linear() * (0.01 * u_G);
      c.n_C = -(grasp.X_OG.linear() * u_G);
      contacts.push_back(c);
    }
    grasp::evaluator::EvalWorkspace workspace;
    grasp::evaluator::EvalRequest request;
    request.contacts = contacts;
    eval = grasp::evaluator::Evaluate(box.model, workspace, request);
    grasp.min_radius = eval.min_radius_exact;
    grasp.worst_direction = eval.worst_direction;
    grasp.p_OWorst = object.mesh.vertices.row(eval.worst_vertex).transpose();
    grasp.has_worst = true;
  }
};

}  // namespace

TEST_CASE("Validate: four point-like fingertips on the paper's box break at S x grip force",
          "[validate][physics][hand][paper]") {
  FourContactBox box;
  REQUIRE(box.eval.force_closure);
  ValidateRequest request;
  request.object = &box.object;
  request.gripper = box.hand;
  request.params = QuickParams();
  request.params.shake_cycles = 0;
  request.params.grip_force = 20.0;
  request.params.push_rate = 5.0;
  // a rotational slip judged at 0.5 degrees: at the default 3 degrees the fingertips must
  // already spread as the box turns (a second-order effect the evaluator's fixed contacts do
  // not have), which adds 29 % here; at 1 degree 10 %, at 0.5 degrees 6 %, at 0.25 degrees 4 %
  request.params.slip_angle = 0.5;
  // the weakest direction at the worst vertex, and a load along -z at the centre (the README's
  // convention: the limit is mu = 0.3 grip forces, every friction edge pointing up)
  SimGrasp down = box.grasp;
  down.rank = 1;
  down.worst_direction = -Eigen::Vector3d::UnitZ();
  down.p_OWorst = Eigen::Vector3d::Zero();
  down.min_radius = ResistedAtCentroid(PaperBox().model, box.contacts, down.worst_direction, 0.3);
  CHECK(down.min_radius == Approx(0.3).epsilon(1e-6));
  request.grasps = {box.grasp, down};
  const ValidateResult result = grasp::validate::Validate(request);
  for (const GraspValidation& v : result.validations) {
    INFO("rank " << v.rank << " " << grasp::validate::ToString(v.status) << ": breaking "
                 << v.breaking_force.value_or(-1) << " N, predicted " << v.predicted_force
                 << " N, slip " << v.slip_distance << " m " << v.slip_angle << " deg");
    CHECK(v.status == grasp::validate::SimStatus::kOk);
    CHECK(v.settle_contacts == 4);
    CHECK(v.hold_success);
    REQUIRE(v.force_ratio);
    CHECK(*v.force_ratio == Approx(1.0).epsilon(kForceTol));
  }
}

TEST_CASE(
    "Validate: a URDF jaw on a linkage presses with its grip force, and the breaking force along "
    "the pads is mu x grip",
    "[validate][physics][urdf]") {
  grasp::io::testing::ScratchDir dir;
  dir.Write("hinge_jaw.urdf", grasp::testing::HingeJawUrdf());
  const grasp::gripper::Gripper jaw =
      grasp::io::LoadGripper(dir.Write("hinge.yaml", grasp::testing::HingeJawYaml()));
  const grasp::gripper::KinematicGripper& k = *jaw.kinematic;
  SimObject object;
  object.mesh = PaperBox().model.mesh;
  // the Panda's top grasp with the hinge jaw: its pads (the hinges at about 0.15 rad) touch the
  // box's x faces, 20 mm apart
  SimGrasp g = TopGrasp();
  grasp::gripper::KinematicsWorkspace workspace;
  const double s = grasp::gripper::SolvePadGap(k, 0.020, &workspace);
  g.q = grasp::gripper::JointValuesFromActuated(k.tree(), grasp::gripper::ActuatedAlongPath(k, s));
  g.q_open = grasp::gripper::JointValuesFromActuated(k.tree(), k.q_open);
  ValidateRequest request;
  request.object = &object;
  request.gripper = jaw;
  request.grasps = {g};
  request.params = QuickParams();
  // the pad elements' springs act between the box and 50 g links on hinges, whose inverse
  // weight is large: at the default 0.5 ms the box is thrown out while settling, at 0.25 ms it
  // settles (docs/simulation-model.md, "Time step")
  request.params.timestep = 0.00025;
  const ValidateResult result = grasp::validate::Validate(request);
  REQUIRE(result.validations.size() == 1);
  const GraspValidation& v = result.validations[0];
  INFO(grasp::validate::ToString(v.status)
       << " " << v.message << ": normal force " << v.settle_normal_force << " N, breaking "
       << v.breaking_force.value_or(-1) << " N, settle " << v.settle_distance << " m "
       << v.settle_angle << " deg");
  CHECK(v.status == grasp::validate::SimStatus::kOk);
  CHECK(v.hold_success);
  CHECK(v.settle_distance < 0.001);
  CHECK(v.settle_contacts >= 2 * 4);  // the pad grids on the flat faces
  CHECK(v.max_penetration < 0.001);
  // the hinge motor's torque, through the pads' normal speed, squeezes with 25 N a pad: the
  // simulated contacts press with 50 N in all
  CHECK(v.settle_normal_force == Approx(50.0).epsilon(0.03));
  REQUIRE(v.breaking_force);
  CHECK(*v.breaking_force == Approx(0.3 * 50.0).epsilon(kForceTol));
}

TEST_CASE("Validate: planned grasps of a URDF hand: its fingers close on their joints and hold",
          "[validate][physics][urdf][hand]") {
  grasp::io::testing::ScratchDir dir;
  dir.Write("hand.urdf", grasp::testing::HandUrdf());
  const grasp::gripper::Gripper hand =
      grasp::io::LoadGripper(dir.Write("hand.yaml", grasp::testing::HandYaml()));
  SimObject object;
  ValidateRequest request;
  request.grasps = PlannedSimGrasps(Can(), hand, 100, 4, &object);
  // three distinct grasps of the 100 draws in the gcc Release build, one in clang's
  REQUIRE(!request.grasps.empty());
  request.object = &object;
  request.gripper = hand;
  request.params = QuickParams();
  request.params.grip_force = 20.0;
  const ValidateResult result = grasp::validate::Validate(request);
  REQUIRE(result.validations.size() == request.grasps.size());
  int held = 0;
  for (const GraspValidation& v : result.validations) {
    INFO("rank " << v.rank << " " << grasp::validate::ToString(v.status) << " " << v.message
                 << ": settle " << v.settle_distance << " m " << v.settle_angle << " deg, "
                 << v.settle_contacts << " contacts, normal force " << v.settle_normal_force
                 << " N, hold " << v.hold_distance << " m, breaking "
                 << v.breaking_force.value_or(-1) << " N, predicted " << v.predicted_force << " N");
    CHECK(v.status == grasp::validate::SimStatus::kOk);
    CHECK(v.max_penetration < 0.001);
    // every finger within kTouchGap; over-constrained, one may carry no load
    CHECK(v.settle_contacts >= 2);
    CHECK(v.settle_distance < 0.005);
    // the simulated squeeze: the fingers' joint motors press with about the grip force, less
    // where a finger meets the can at a slant (measured 16.8 to 20.4 N)
    CHECK(v.settle_normal_force > 0.8 * 20.0);
    CHECK(v.settle_normal_force < 1.1 * 20.0);
    held += v.hold_success ? 1 : 0;
  }
  // most hold: of three, ranks 0 and 1 (measured); rank 2's S is 20 times smaller (0.03 N
  // predicted)
  CHECK(2 * held > static_cast<int>(result.validations.size()));
}
