// The flight through air: the prediction against Bullet itself (one btRigidBody of the ring's mass
// and inertia in a bare btDiscreteDynamicsWorld, the air wrench applied each step by
// ApplyAirWrench and the body turned as PhysicsWorld turns it), the vacuum's closed form with the
// air at zero, and the shooting solver for every release rule, checked in Bullet too.

#include "core/flight/air_flight.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>

#include "core/errors.h"
#include "core/math/free_rotation.h"
#include "core/math/pose.h"
#include "core/physics/air_wrench.h"
#include "core/physics/bullet_convert.h"

namespace ringtoss {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
const Vector3d kGravity(0.0, 0.0, -9.81);
constexpr double kStep = 0.001;

AirSettings Air() {
  AirSettings air;
  air.enabled = true;
  return air;
}

// A 50 g ring: light enough that the air moves it by centimetres in half a second.
AirBody Ring(double mass_kg = 0.05) {
  RingSpec ring;
  ring.mass_kg = mass_kg;
  return RingAirBody(ring, RingShapeOptions{});
}

Eigen::Matrix3d InertiaW(const Eigen::Matrix3d& R, const Vector3d& I_B) { return R * I_B.asDiagonal() * R.transpose(); }

// One free body in a bare Bullet world, stepped as PhysicsWorld::Step steps the thrown body: the
// air wrench from the step's start, then its free turn (StartFreeTurn / FinishFreeTurn) around
// stepSimulation.
class BareWorld {
 public:
  BareWorld(const AirSettings& air, const AirBody& body, const FreeBodyState& start)
      : air_(air), body_(body), shape_(0.05) {
    world_.setGravity(ToBt(kGravity));
    btRigidBody::btRigidBodyConstructionInfo info(body.mass_kg, nullptr, &shape_, ToBt(body.I_B_kgm2));
    info.m_startWorldTransform = ToBt(start.X_WB);
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    rigid_ = std::make_unique<btRigidBody>(info);
    rigid_->setActivationState(DISABLE_DEACTIVATION);
    rigid_->setFlags(0);
    rigid_->setLinearVelocity(ToBt(start.v_WB));
    rigid_->setAngularVelocity(ToBt(start.w_WB));
    world_.addRigidBody(rigid_.get());
  }
  ~BareWorld() { world_.removeRigidBody(rigid_.get()); }

  void Step() {
    ApplyAirWrench(*rigid_, air_, body_, kGravity);
    const Vector3d& I_B = body_.I_B_kgm2;
    const Eigen::Matrix3d R_before = ToEigen(rigid_->getWorldTransform().getBasis());
    const Vector3d L_before = InertiaW(R_before, I_B) * ToEigen(rigid_->getAngularVelocity());
    const Eigen::Matrix3d R_free = RotateFreely(R_before, L_before, I_B, kStep);
    const Vector3d w_free = InertiaW(R_free, I_B.cwiseInverse()) * L_before;
    rigid_->setAngularVelocity(ToBt(w_free));
    world_.stepSimulation(kStep, 0, kStep);
    const Vector3d dw = ToEigen(rigid_->getAngularVelocity()) - w_free;
    const Vector3d L = L_before + InertiaW(R_before, I_B) * dw;
    const Eigen::Matrix3d R_after = RotateFreely(R_before, L, I_B, kStep);
    btTransform X = rigid_->getWorldTransform();
    X.setBasis(ToBt(R_after));
    rigid_->setAngularVelocity(ToBt(Vector3d(InertiaW(R_after, I_B.cwiseInverse()) * L)));
    rigid_->setCenterOfMassTransform(X);
  }

  FreeBodyState State() const {
    return {ToEigen(rigid_->getWorldTransform()), ToEigen(rigid_->getLinearVelocity()),
            ToEigen(rigid_->getAngularVelocity())};
  }

 private:
  AirSettings air_;
  AirBody body_;
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_{&configuration_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &configuration_};
  btSphereShape shape_;  // never touches anything: only the body's mass properties matter
  std::unique_ptr<btRigidBody> rigid_;
};

FreeBodyState RandomLaunch(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  FreeBodyState s;
  s.X_WB = MakePose(Vector3d(unit(rng), unit(rng), 1.5 + 0.5 * unit(rng)),
                    Vector3d(kPi * unit(rng), kPi * unit(rng), kPi * unit(rng)));
  s.v_WB = Vector3d(4.0 * unit(rng), 4.0 * unit(rng), 2.0 + 2.0 * unit(rng));
  s.w_WB = 20.0 * Vector3d(unit(rng), unit(rng), unit(rng));
  return s;
}

TEST(AirFlight, MatchesBulletWithTheWrenchAppliedEachStep) {
  std::mt19937 rng(1313);
  const AirSettings air = Air();
  const AirBody ring = Ring();
  double worst_m = 0.0, least_air_effect_m = 1e9;
  for (int launch = 0; launch < 50; ++launch) {
    const FreeBodyState start = RandomLaunch(rng);
    constexpr int kSteps = 500;
    const std::vector<FreeBodyState> predicted = AirFlightStates(air, ring, start, kGravity, kStep, kSteps);
    BareWorld bullet(air, ring, start);
    for (int k = 1; k <= kSteps; ++k) {
      bullet.Step();
      const double gap = (bullet.State().X_WB.translation() - predicted[k].X_WB.translation()).norm();
      worst_m = std::max(worst_m, gap);
      ASSERT_LT(gap, 1e-6) << "launch " << launch << " step " << k;
    }
    const double turn = Eigen::AngleAxisd(bullet.State().X_WB.linear().transpose() * predicted.back().X_WB.linear()).angle();
    EXPECT_LT(turn, 1e-9) << launch;
    const Vector3d vacuum = DiscreteFlightPosition(start.X_WB.translation(), start.v_WB, kGravity, kStep, kSteps);
    least_air_effect_m = std::min(least_air_effect_m, (predicted.back().X_WB.translation() - vacuum).norm());
  }
  EXPECT_LT(worst_m, 1e-9);
  EXPECT_GT(least_air_effect_m, 5e-3);  // the air did move every launch: the test can fail
}

TEST(AirFlight, ZeroAirIsTheVacuumClosedForm) {
  std::mt19937 rng(7);
  AirSettings air = Air();
  air.density_kg_m3 = 0.0;
  air.viscosity_Pa_s = 0.0;
  const FreeBodyState start = RandomLaunch(rng);
  const std::vector<FreeBodyState> states = AirFlightStates(air, Ring(), start, kGravity, kStep, 800);
  for (int k = 0; k <= 800; k += 40) {
    const Vector3d exact = DiscreteFlightPosition(start.X_WB.translation(), start.v_WB, kGravity, kStep, k);
    EXPECT_LT((states[k].X_WB.translation() - exact).norm(), 1e-12) << k;
  }
  const auto air_crossing = PredictAirCrossing(air, Ring(), start, kGravity, kStep, 0.5, 5.0);
  const auto vacuum = PredictDescendingCrossing(start.X_WB.translation(), start.v_WB, kGravity, kStep, 0.5, 5.0);
  ASSERT_TRUE(air_crossing && vacuum);
  EXPECT_EQ(air_crossing->step, vacuum->step);
  EXPECT_LT((air_crossing->p_W - vacuum->p_W).norm(), 1e-12);
  EXPECT_NEAR(air_crossing->t_s, vacuum->t_s, 1e-12);
}

// The study's throw: released level and spinning from 1.0 m up, to a peg top 2 m away.
ShootingProblem StudyThrow(ReleaseRule rule) {
  ShootingProblem problem;
  problem.release.X_WB = MakePose(Vector3d(0.0, 0.0, 1.0), Vector3d(0.0, 0.0, 0.0));
  problem.release.w_WB = Vector3d(0.0, 0.0, 6.0);
  problem.p_goal_W = Vector3d(1.6, 1.2, 0.3);
  problem.rule = rule;
  problem.direction_W = Vector3d(0.8, 0.6, 0.25);
  problem.flight_time_s = 0.45;
  return problem;
}

// Fly the solution in Bullet and find where it crosses the goal's height (or is at flight time).
Vector3d BulletArrival(const AirSettings& air, const AirBody& body, const ShootingProblem& problem,
                       const Vector3d& v0_W) {
  FreeBodyState start = problem.release;
  start.v_WB = v0_W;
  BareWorld bullet(air, body, start);
  std::vector<TrajectorySample> samples{{0.0, start.X_WB.translation()}};
  for (int k = 1; k <= 3000; ++k) {
    bullet.Step();
    samples.push_back({k * kStep, bullet.State().X_WB.translation()});
  }
  if (problem.rule == ReleaseRule::kFixedFlightTime) {
    const int n = static_cast<int>(std::floor(problem.flight_time_s / kStep));
    const double alpha = problem.flight_time_s / kStep - n;
    return samples[n].p_W + alpha * (samples[n + 1].p_W - samples[n].p_W);
  }
  const auto crossing = FindDescendingCrossing(samples, problem.p_goal_W.z());
  return crossing ? crossing->p_W : Vector3d::Constant(1e9);
}

TEST(AirShooting, EveryRuleHitsTheGoalInBullet) {
  const AirSettings air = Air();
  const AirBody ring = Ring();
  for (const ReleaseRule rule : {ReleaseRule::kLevel, ReleaseRule::kFixedDirection, ReleaseRule::kFixedFlightTime}) {
    const ShootingProblem problem = StudyThrow(rule);
    const ShootingSolution solution = SolveReleaseThroughAir(air, ring, problem, kGravity, kStep);
    const Vector3d arrival = BulletArrival(air, ring, problem, solution.v0_W);
    // kFixedDirection solves the range only; the goal lies in the direction's vertical plane, and
    // a ring spinning about its vertical axis drifts sideways by its Magnus force (reported).
    if (rule == ReleaseRule::kFixedDirection) {
      const Vector3d d_h = Vector3d(0.8, 0.6, 0.0);
      EXPECT_NEAR((arrival - problem.p_goal_W).dot(d_h), 0.0, 1e-6);
      EXPECT_NEAR((solution.v0_W.normalized() - problem.direction_W.normalized()).norm(), 0.0, 1e-12);
    } else {
      EXPECT_LT((arrival - problem.p_goal_W).norm(), 1e-6) << static_cast<int>(rule);
      EXPECT_LT(solution.miss_m, 1e-8);
    }
    if (rule == ReleaseRule::kLevel) {
      EXPECT_NEAR(solution.v0_W.z(), 0.0, 1e-15);
    }
    // The air matters: the vacuum's release would miss by more than a centimetre.
    ShootingProblem vacuum_problem = problem;
    AirSettings vacuum = air;
    vacuum.enabled = false;
    const ShootingSolution in_vacuum = SolveReleaseThroughAir(vacuum, ring, vacuum_problem, kGravity, kStep);
    EXPECT_GT((BulletArrival(air, ring, problem, in_vacuum.v0_W) - problem.p_goal_W).norm(), 0.01);
  }
}

TEST(AirShooting, UnreachableThroughAirSaysSo) {
  // The study's 1 g ring is lighter than the 2.1 g of air it displaces: it cannot come down.
  AirSettings thick = Air();
  try {
    SolveReleaseThroughAir(thick, Ring(0.001), StudyThrow(ReleaseRule::kLevel), kGravity, kStep);
    FAIL() << "expected PlanError";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("does not come down"), std::string::npos) << e.what();
  }
  // Dense enough that 30 m/s does not carry it 2 m while it falls 0.7 m.
  thick.density_kg_m3 = 200.0;
  AirBody heavy = Ring(2.0);
  try {
    SolveReleaseThroughAir(thick, heavy, StudyThrow(ReleaseRule::kLevel), kGravity, kStep);
    FAIL() << "expected PlanError";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
  }
  ShootingProblem below = StudyThrow(ReleaseRule::kLevel);
  below.p_goal_W.z() = 1.5;
  EXPECT_THROW(SolveReleaseThroughAir(Air(), Ring(), below, kGravity, kStep), PlanError);
  EXPECT_THROW(SolveReleaseThroughAir(Air(), Ring(), StudyThrow(ReleaseRule::kLevel), kGravity, 0.0), InputError);
}

}  // namespace
}  // namespace ringtoss
