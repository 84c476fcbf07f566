// The btMultiBody built from the URDF against our own inverse dynamics (itself checked against
// KDL): torques τ = ID(q, q̇, q̈) must make Bullet accelerate the joints by q̈. This catches any
// error in the merged bodies' masses, centres of mass, rotated inertia frames and joint placement.

#include "core/physics/robot_multibody.h"

#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <random>

#include "core/dynamics/inverse_dynamics.h"
#include "core/kinematics/kinematics.h"
#include "core/math/pose.h"

namespace ringtoss {
namespace {

// A bare multibody world with Bullet's default collision set-up.
struct BareWorld {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
};

TEST(RobotMultibodyTest, BulletAccelerationsMatchOurInverseDynamics) {
  const RobotModel robot = RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf");
  BareWorld bare;
  btMultiBodyDynamicsWorld& world = bare.world;
  const Eigen::Vector3d gravity_W(0, 0, -9.81);
  world.setGravity(btVector3(0, 0, -9.81));
  // A tilted base: gravity must enter through the base pose too.
  const Eigen::Isometry3d X_WBase = MakePose(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(0.2, -0.1, 0.7));
  // No collision with anything (the robot is alone; self-collision is off).
  RobotMultibody multibody(robot, X_WBase, world, 1.0, btBroadphaseProxy::DefaultFilter, 0);
  InverseDynamics dynamics(robot);

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = robot.num_positions();
  const double h = 1e-4;
  world.getSolverInfo().m_numIterations = 1;
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int k = 0; k < n; ++k) {
      const JointLimits& limits = robot.joints()[robot.movable_joints()[k]].limits;
      // Inside the limits (the limit constraints must stay inactive), finite velocities.
      q(k) = 0.5 * (limits.lower + limits.upper) + 0.4 * (limits.upper - limits.lower) * unit(rng);
      qd(k) = 0.5 * unit(rng) * std::min(limits.velocity, 1.0);
      qdd(k) = 2.0 * unit(rng);
    }
    multibody.SetState(q, qd);
    const Eigen::VectorXd tau = dynamics.Compute(q, qd, qdd, gravity_W, X_WBase);
    multibody.AddJointEfforts(tau);
    world.stepSimulation(h, 0, h);
    const Eigen::VectorXd qdd_bullet = (multibody.qd() - qd) / h;
    worst = std::max(worst, (qdd_bullet - qdd).cwiseAbs().maxCoeff());
  }
  // Semi-implicit Euler: q̇ advances by h·q̈(q, q̇, τ) exactly; what remains is round-off.
  EXPECT_LT(worst, 1e-6) << "max |q̈_bullet - q̈| = " << worst;
}

TEST(RobotMultibodyTest, MergedBodiesKeepTheUrdfMass) {
  const RobotModel robot = RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf");
  BareWorld bare;
  btMultiBodyDynamicsWorld& world = bare.world;
  RobotMultibody multibody(robot, Eigen::Isometry3d::Identity(), world, 1.0, btBroadphaseProxy::DefaultFilter,
                           btBroadphaseProxy::AllFilter);
  double urdf_mass = 0.0;
  for (const Link& link : robot.links()) urdf_mass += link.inertial ? link.inertial->mass_kg : 0.0;
  double built_mass = 0.0;
  for (int b = -1; b < robot.num_positions(); ++b) built_mass += multibody.body_inertia(b).mass_kg;
  EXPECT_NEAR(built_mass, urdf_mass, 1e-12);
  // Link 7 carries the gripper body (fixed): 1.2 + 0.99 kg.
  EXPECT_NEAR(multibody.body_inertia(6).mass_kg, 1.2 + 0.99, 1e-9);
  // Bullet's link poses equal our forward kinematics.
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(robot.num_positions(), -0.5, 0.6);
  q(7) = q(8) = 0.02;
  multibody.SetState(q, Eigen::VectorXd::Zero(q.size()));
  const auto X_WL = ComputeLinkPoses(robot, q);
  for (std::size_t l = 0; l < X_WL.size(); ++l) {
    EXPECT_LT((multibody.LinkPose(static_cast<int>(l)).matrix() - X_WL[l].matrix()).norm(), 1e-12) << l;
  }
}

}  // namespace
}  // namespace ringtoss
