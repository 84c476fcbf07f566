// The released finger's opening, as the planner models it (PlannedFingerOpening, finger_loop.h),
// against two independent truths: the continuous spring-damper's ramp response in closed form
// (the lag c/k the gains give), and the physics world's own finger (Bullet) for the light Panda
// and UR5e fingers, which the old explicit loop made chatter at the force limit.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/physics/finger_loop.h"
#include "core/physics/physics_world.h"
#include "core/planning/toss_plan.h"
#include "core/scene/robot_roles.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

std::string ScenePath(const std::string& name) { return std::string(RINGTOSS_SOURCE_DIR) + "/scenes/" + name; }

// x(t) for m x'' + c x' + k x = k (r0 + v t) from rest at 0, overdamped:
// x = r0 (1 + (s2 e^{s1 t} − s1 e^{s2 t}) / (s1 − s2)) + v (t − c/k + A e^{s1 t} + B e^{s2 t}).
double ReferenceResponse_m(double m, double c, double k, double r0, double v, double t) {
  const double root = std::sqrt(c * c - 4 * m * k);
  const double s1 = (-c + root) / (2 * m), s2 = (-c - root) / (2 * m);
  // x(0) = 0: A + B = c/k; x'(0) = 0: s1 A + s2 B = −1.
  const double A = (-1.0 - s2 * c / k) / (s1 - s2);
  const double B = c / k - A;
  const double e1 = std::exp(s1 * t), e2 = std::exp(s2 * t);
  return r0 * (1.0 + (s2 * e1 - s1 * e2) / (s1 - s2)) + v * (t - c / k + A * e1 + B * e2);
}

TEST(FingerOpeningTest, FollowsTheContinuousLoopsRampResponseLaggingByDampingOverStiffness) {
  for (const double mass_kg : {0.015, 0.02, 0.05}) {  // the Panda's, the UR5e gripper's, the WSG 50's finger
    FingerLoop loop;
    loop.mass_kg = mass_kg;
    const double v = 0.42;
    // A travel long enough that the reference ramps for the whole 0.2 s; a force limit never reached.
    const std::vector<double> q = FingerOpening(loop, 0.0, 1.0, v, 1e6, 200);
    for (int i = 1; i <= 200; ++i) {
      const double t = i * loop.time_step_s;
      // The step's two O(h) offsets cancel to first order: its reference runs a step ahead (it moves
      // before the force), and the implicit stiffness adds k h of damping.
      const double exact = ReferenceResponse_m(mass_kg, loop.damping_Ns_per_m, loop.stiffness_N_per_m, 0.0, v, t);
      EXPECT_NEAR(q[i], exact, 1e-4) << "m = " << mass_kg << " kg, t = " << t << " s";
    }
    // Late in the ramp the finger trails its reference by v c/k (8.4 mm: 20 ms at 0.42 m/s).
    const double lag_m = 200 * loop.time_step_s * v - q[200];
    EXPECT_NEAR(lag_m, v * loop.damping_Ns_per_m / loop.stiffness_N_per_m, 1e-4) << "m = " << mass_kg;
  }
}

TEST(FingerOpeningTest, ImplicitLoopIsStableWhereTheExplicitOneDiverges) {
  FingerLoop loop;
  loop.mass_kg = 0.015;  // c h / m = 2.7 > 2: the explicit loop's step multiplies a rate error by −1.7
  double qd = 1e-3;
  for (int i = 0; i < 100; ++i) qd += loop.time_step_s * FingerLoopForce(loop, 0.0, 0.0, qd) / loop.mass_kg;
  EXPECT_LT(std::abs(qd), 1e-3);
  double qd_explicit = 1e-3;
  for (int i = 0; i < 100; ++i) qd_explicit += loop.time_step_s * (-loop.damping_Ns_per_m * qd_explicit) / loop.mass_kg;
  EXPECT_GT(std::abs(qd_explicit), 1.0);
}

// The world's fingers, told to open from the tube's width with nothing between them, against the
// planner's model: within 0.1 mm, opening monotonically (no chatter).
void ExpectWorldFingerMatchesThePlannersModel(const std::string& scene_file) {
  SCOPED_TRACE(scene_file);
  const LoadedScene loaded = LoadSceneFile(ScenePath(scene_file));
  const ResolvedRoles roles = ResolveRobotRoles(loaded.robot, loaded.scene.robot.roles);
  PhysicsWorld probe(loaded.scene, loaded.robot, InitialPositions(loaded.scene, loaded.robot), PhysicsSettings{});
  GraspPlan grasp;
  grasp.closed_width_m = probe.gripper_min_width_m();
  grasp.open_width_m = probe.gripper_max_width_m();
  grasp.held_width_m = 2 * loaded.scene.ring.minor_radius_m;
  Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const double q_on_tube = 0.5 * (grasp.held_width_m - grasp.closed_width_m);
  for (int k : roles.finger_q_indices()) q(k) = q_on_tube;
  PhysicsWorld world(loaded.scene, loaded.robot, q, PhysicsSettings{});
  world.CommandGripperWidth(grasp.open_width_m);
  const int steps = 120;
  const std::vector<double> planned = PlannedFingerOpening(loaded.robot, loaded.scene, grasp, steps);
  double q_prev = q_on_tube, worst_m = 0.0;
  for (int i = 1; i <= steps; ++i) {
    world.Step(1);
    const double q_world = 0.5 * (world.gripper_width_m() - grasp.closed_width_m);
    worst_m = std::max(worst_m, std::abs(q_world - planned[i]));
    EXPECT_GE(q_world, q_prev - 1e-6) << "step " << i << ": the finger moved back in";
    q_prev = q_world;
  }
  EXPECT_LT(worst_m, 1e-4);
  EXPECT_GT(q_prev, q_on_tube + 5e-3);  // it did open
}

TEST(FingerOpeningTest, PandaFingerOpensAsPlanned) { ExpectWorldFingerMatchesThePlannersModel("panda_toss.yaml"); }
TEST(FingerOpeningTest, Ur5eFingerOpensAsPlanned) { ExpectWorldFingerMatchesThePlannersModel("ur5e_toss.yaml"); }
TEST(FingerOpeningTest, Wsg50FingerOpensAsPlanned) { ExpectWorldFingerMatchesThePlannersModel("ring_toss.yaml"); }

}  // namespace
}  // namespace ringtoss
