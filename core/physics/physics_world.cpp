#include "core/physics/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/dynamics/inverse_dynamics.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/bullet_convert.h"
#include "core/physics/capsule_box_collision.h"
#include "core/physics/cone_friction_solver.h"
#include "core/physics/direct_contact_solver.h"
#include "core/physics/free_rotation.h"
#include "core/physics/ring_shape.h"
#include "core/physics/robot_multibody.h"
#include "core/scene/scene_state.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"

namespace ringtoss {
namespace {

// Sanity bounds: beyond these the simulation has blown up.
constexpr double kMaxSpeed_mps = 100.0;
constexpr double kMaxDistance_m = kMaxSceneDistance_m;
constexpr double kMaxAngularSpeed_radps = 1000.0;
constexpr double kMaxJointSpeed = 50.0;  // rad/s or m/s; Bullet clamps at 100
// A trajectory's reference acceleration beyond this cannot be tracked by any joint (rad/s², m/s²).
constexpr double kMaxJointAcceleration = 1e5;
// A trajectory longer than this many steps is not followed (the checks above sample every step).
constexpr long long kMaxTrajectorySteps = 10'000'000;
// A contact counts as touching within this distance (m).
constexpr double kTouchDistance_m = 1e-4;
// Ground: a plane bounded, for the broadphase, by a large slab (see GroundPlaneShape).
constexpr double kGroundHalfSize_m = 20.0;
constexpr double kGroundHalfThickness_m = 0.5;
// Joint motors: position gain (fraction of the error corrected per step) and velocity gain.
constexpr double kMotorPositionGain = 0.2;
constexpr double kMotorVelocityGain = 1.0;

// The ground: a plane z = 0 (in its body frame) whose bounding box is the slab |x|, |y| <= half
// size, -2 half thicknesses <= z <= 0. A plane's narrowphase against a ring capsule is one support
// point (a box costs a GJK run per capsule: most of a resting ring's collision time), and the
// finite bounding box lets the broadphase skip the ground while the ring is in the air (a plain
// btStaticPlaneShape's infinite one overlaps every capsule every step).
class GroundPlaneShape : public btStaticPlaneShape {
 public:
  GroundPlaneShape() : btStaticPlaneShape(btVector3(0, 0, 1), 0) {}
  void getAabb(const btTransform& X_WG, btVector3& aabb_min, btVector3& aabb_max) const override {
    btTransformAabb(btVector3(-kGroundHalfSize_m, -kGroundHalfSize_m, -2 * kGroundHalfThickness_m),
                    btVector3(kGroundHalfSize_m, kGroundHalfSize_m, 0), getMargin(), X_WG, aabb_min, aabb_max);
  }
};

std::string Fmt(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

// A pose set from outside: finite and within the bounds at which stepping would stop as absurd,
// so a bad value is refused before anything changes.
void CheckFinite(const Eigen::Isometry3d& X, const char* what) { CheckPoseFinite(X, what); }

void CheckVelocity(const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W, const char* what) {
  if (!v_W.allFinite() || !w_W.allFinite()) throw InputError(std::string(what) + " velocity must be finite");
  // The components first: the norm of 1e300s overflows.
  if (v_W.cwiseAbs().maxCoeff() > kMaxSpeed_mps || v_W.norm() > kMaxSpeed_mps) {
    throw InputError(std::string(what) + " velocity (" + ShortestText(v_W.x()) + ", " + ShortestText(v_W.y()) + ", " +
                     ShortestText(v_W.z()) + ") m/s is faster than the simulation's " + ShortestText(kMaxSpeed_mps) +
                     " m/s");
  }
  if (w_W.cwiseAbs().maxCoeff() > kMaxAngularSpeed_radps || w_W.norm() > kMaxAngularSpeed_radps) {
    throw InputError(std::string(what) + " angular velocity (" + ShortestText(w_W.x()) + ", " + ShortestText(w_W.y()) +
                     ", " + ShortestText(w_W.z()) + ") rad/s is faster than the simulation's " +
                     ShortestText(kMaxAngularSpeed_radps) + " rad/s");
  }
}

// Which of the robot's joints are the gripper's fingers: its two prismatic joints.
struct GripperJoints {
  int left = -1;   // q indices
  int right = -1;
  double closed_gap_m = 0.0;  // pad gap at q = 0
  double max_travel_m = 0.0;  // per finger
  double effort_limit_N = 0.0;
  double pad_width_m = 0.0;   // the first pad's face across the finger (see PadSpinningFriction_m)
};

std::optional<GripperJoints> FindGripper(const RobotModel& robot) {
  std::vector<int> prismatic;
  for (int k = 0; k < robot.num_positions(); ++k) {
    if (robot.joints()[robot.movable_joints()[k]].type == JointType::kPrismatic) prismatic.push_back(k);
  }
  if (prismatic.size() != 2) return std::nullopt;
  const Joint& a = robot.joints()[robot.movable_joints()[prismatic[0]]];
  const Joint& b = robot.joints()[robot.movable_joints()[prismatic[1]]];
  if (a.parent_link != b.parent_link) return std::nullopt;
  GripperJoints g;
  g.left = prismatic[0];
  g.right = prismatic[1];
  // Pad gap at q = 0: the inner faces of the fingers' boxes along the first finger's axis.
  const Eigen::Vector3d axis_P = (a.X_PJ.rotation() * a.axis_J).normalized();  // opening direction of a
  auto inner_face = [&](const Joint& j) {
    // The finger box's extreme point towards the centre line, measured along axis_P.
    const Eigen::Vector3d open_P = (j.X_PJ.rotation() * j.axis_J).normalized();
    double best = std::numeric_limits<double>::infinity();
    for (const CollisionShape& shape : robot.links()[j.child_link].collisions) {
      if (shape.type != ShapeType::kBox) continue;
      const Eigen::Isometry3d X_PS = j.X_PJ * shape.X_LS;
      // Support point of the box in the closing direction (-open_P).
      Eigen::Vector3d p = X_PS.translation();
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = X_PS.rotation().col(i) * shape.box_size_m(i) / 2;
        p += (e.dot(-open_P) > 0 ? e : -e);
      }
      best = std::min(best, p.dot(open_P));
    }
    return best;  // distance of the inner face from the centre line, along this finger's opening axis
  };
  const double face_a = inner_face(a);
  const double face_b = inner_face(b);
  if (!std::isfinite(face_a) || !std::isfinite(face_b) || axis_P.dot(b.X_PJ.rotation() * b.axis_J) > -0.99) {
    return std::nullopt;
  }
  g.closed_gap_m = face_a + face_b;
  // The pad face's width across the finger: perpendicular to the squeeze and to the finger's
  // length (the direction from the hand's origin to the pad).
  for (const CollisionShape& shape : robot.links()[a.child_link].collisions) {
    if (shape.type != ShapeType::kBox) continue;
    const Eigen::Isometry3d X_PS = a.X_PJ * shape.X_LS;
    Eigen::Vector3d along_P = X_PS.translation() - X_PS.translation().dot(axis_P) * axis_P;
    if (along_P.norm() < 1e-9) continue;
    const Eigen::Vector3d across_P = axis_P.cross(along_P).normalized();
    double width_m = 0.0;
    for (int i = 0; i < 3; ++i) width_m += std::abs(X_PS.rotation().col(i).dot(across_P)) * shape.box_size_m(i);
    g.pad_width_m = std::max(g.pad_width_m, width_m);
  }
  g.max_travel_m = std::min(a.limits.upper, b.limits.upper);
  g.effort_limit_N = std::min(a.limits.effort, b.limits.effort);
  return g;
}

// Torsional friction of a finger pad (Bullet's spinning friction, a length) with sliding friction
// mu_pad. A flat pad pressing the ring's tube touches it along a line across the pad face: the
// pads press the ring's flat faces, whose crest circle (radius R = 0.1 m) lies in the pad's plane
// and departs from a 20 mm face by its sagitta, 0.5 mm, which any compliance takes up. Bullet's
// manifold gives one point per pad instead, about which the held ring can pivot freely. Friction
// along a line of length L under a uniform load N resists twisting about the normal up to
// mu·N·L/4 (the integral of |s|·N/L over the line); Bullet bounds it by (s_pad·mu_ring +
// s_ring·mu_pad)·N, so s_pad = mu_pad·L/4: 5 mm for the WSG 50's 20 mm pads.
double PadSpinningFriction_m(const GripperJoints& gripper, double pad_friction) {
  return pad_friction * gripper.pad_width_m / 4;
}

}  // namespace

const char* SceneBodyName(SceneBody body) {
  switch (body) {
    case SceneBody::kRobot: return "robot";
    case SceneBody::kRing: return "ring";
    case SceneBody::kPeg: return "peg";
    case SceneBody::kPlatform: return "platform";
    case SceneBody::kGround: return "ground";
  }
  return "?";
}

SceneBody ParseSceneBody(const std::string& name) {
  for (const SceneBody body : {SceneBody::kRobot, SceneBody::kRing, SceneBody::kPeg, SceneBody::kPlatform,
                               SceneBody::kGround}) {
    if (name == SceneBodyName(body)) return body;
  }
  throw InputError("unknown body " + QuotedWord(name) + " (bodies: robot, ring, peg, platform, ground)");
}

const char* ControlModeName(ControlMode mode) {
  return mode == ControlMode::kComputedTorque ? "torque" : "motors";
}

struct PhysicsWorld::Impl {
  Impl(const Scene& scene_in, const RobotModel& robot_model) : scene(scene_in), model(robot_model), dynamics(model) {}

  Scene scene;
  const RobotModel& model;
  InverseDynamics dynamics;

  btDefaultCollisionConfiguration collision_configuration;
  // Capsule-box pairs in closed form (capsule_box_collision.h), both orders; they outlive the
  // dispatcher that uses them.
  CapsuleBoxCollisionAlgorithm::CreateFunc capsule_box, box_capsule;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  btDbvtBroadphase broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  DirectContactSolver* direct_solver = nullptr;  // solver, when it is the direct one
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::unique_ptr<RobotMultibody> robot;
  std::optional<GripperJoints> gripper;
  std::unique_ptr<btMultiBodyGearConstraint> finger_gear;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::unique_ptr<btMultiBodyFixedConstraint> weld;  // the ideal grasp of the thrown object, while it holds
  // The weld's link and the thrown body's frame in it: after every step the body is put exactly
  // there, moving with the link (the constraint alone, solved at the velocity level, lets it lag
  // tens of micrometres on the throw's arc).
  int weld_link = -1;
  Eigen::Isometry3d X_LWelded = Eigen::Isometry3d::Identity();

  RingCollisionShape ring_shape;
  std::unique_ptr<btRigidBody> ring;
  // The ring body's frame is at its centre of mass: p_RCm from the ring's centre (dented ring).
  Eigen::Vector3d p_RCm = Eigen::Vector3d::Zero();
  std::unique_ptr<btCylinderShapeZ> peg_shape;
  std::unique_ptr<btRigidBody> peg;
  std::unique_ptr<btBoxShape> platform_shape;
  std::unique_ptr<btRigidBody> platform;
  std::unique_ptr<GroundPlaneShape> ground_shape;
  std::unique_ptr<btRigidBody> ground;
  SceneBody thrown = SceneBody::kRing;  // the free body: the ring, or the peg in peg_into_ring

  btRigidBody& ThrownBody() const { return thrown == SceneBody::kPeg ? *peg : *ring; }
  // The thrown body's frame B from its centre-of-mass frame: the ring's centre is p_RCm off it.
  Eigen::Vector3d p_BCm() const { return thrown == SceneBody::kPeg ? Eigen::Vector3d::Zero() : p_RCm; }

  // Arm reference: a held position, or a trajectory started at trajectory_start_s.
  Eigen::VectorXd hold_q;
  std::optional<JointTrajectory> trajectory;
  double trajectory_start_s = 0.0;
  std::vector<bool> arm_joint;  // q indices the controller tracks (all but the fingers)

  ~Impl() {
    // Bullet objects refer to each other: remove from the world before anything is freed.
    if (finger_gear) world->removeMultiBodyConstraint(finger_gear.get());
    if (weld) world->removeMultiBodyConstraint(weld.get());
    for (auto& motor : motors) world->removeMultiBodyConstraint(motor.get());
    for (btRigidBody* body : {ring.get(), peg.get(), platform.get(), ground.get()}) {
      if (body) world->removeRigidBody(body);
    }
    robot.reset();
    world.reset();
  }

  std::optional<SceneBody> BodyOf(const btCollisionObject* object) const {
    if (object == ring.get()) return SceneBody::kRing;
    if (object == peg.get()) return SceneBody::kPeg;
    if (object == platform.get()) return SceneBody::kPlatform;
    if (object == ground.get()) return SceneBody::kGround;
    if (robot->BodyOfCollider(object)) return SceneBody::kRobot;
    return std::nullopt;
  }

  std::string LinkName(const btCollisionObject* object) const {
    const auto body = robot->BodyOfCollider(object);
    return body ? model.links()[robot->PrimaryLinkOfBody(*body)].name : std::string();
  }

  // The fingers' colliders (multibody link = q index) get the pads' torsional friction.
  void SetPadSpinningFriction(double pad_friction) {
    if (!gripper) return;
    for (const int finger : {gripper->left, gripper->right}) {
      btMultiBodyLinkCollider* collider = robot->multibody().getLink(finger).m_collider;
      if (collider) collider->setSpinningFriction(PadSpinningFriction_m(*gripper, pad_friction));
    }
  }

  // The thrown body's rotation as a free rigid body's (free_rotation.h), with Bullet's solver for
  // the contacts. Before the step: the body's ω becomes the one free rotation reaches at the
  // step's end (the gyroscopic change), so the contact impulses are solved on top of it. After:
  // L = L_before + the contacts' angular impulse (Bullet applies it through the inertia at the
  // step's start), the turn is free rotation with that L (not Bullet's turn about the final ω,
  // right only for a sphere), and ω = I_W(R_after)⁻¹·L. Bullet's centre-of-mass translation
  // stands. Without contacts L is exactly conserved.
  struct FreeTurn {
    Eigen::Matrix3d R_before;
    Eigen::Vector3d L_before_W;
    Eigen::Vector3d w_free_W;  // ω at the step's end without contacts
  };
  Eigen::Matrix3d InertiaW(const Eigen::Matrix3d& R, const Eigen::Vector3d& I_B) const {
    return R * I_B.asDiagonal() * R.transpose();
  }
  FreeTurn StartFreeTurn(const Eigen::Matrix3d& R_before, double h) {
    btRigidBody& body = ThrownBody();
    const Eigen::Vector3d I_B = ToEigen(body.getInvInertiaDiagLocal()).cwiseInverse();
    FreeTurn turn{R_before, InertiaW(R_before, I_B) * ToEigen(body.getAngularVelocity()), Eigen::Vector3d::Zero()};
    const Eigen::Matrix3d R_free = RotateFreely(R_before, turn.L_before_W, I_B, h);
    turn.w_free_W = InertiaW(R_free, I_B.cwiseInverse()) * turn.L_before_W;
    body.setAngularVelocity(ToBt(turn.w_free_W));
    return turn;
  }
  void FinishFreeTurn(const FreeTurn& turn, double h) {
    btRigidBody& body = ThrownBody();
    const Eigen::Vector3d I_B = ToEigen(body.getInvInertiaDiagLocal()).cwiseInverse();
    const Eigen::Vector3d dw_W = ToEigen(body.getAngularVelocity()) - turn.w_free_W;  // from the contacts
    const Eigen::Vector3d L_W = turn.L_before_W + InertiaW(turn.R_before, I_B) * dw_W;
    const Eigen::Matrix3d R_after = RotateFreely(turn.R_before, L_W, I_B, h);
    btTransform X_WCm = body.getWorldTransform();
    X_WCm.setBasis(ToBt(R_after));
    body.setAngularVelocity(ToBt(Eigen::Vector3d(InertiaW(R_after, I_B.cwiseInverse()) * L_W)));
    body.setCenterOfMassTransform(X_WCm);  // also the world inertia, and the interpolation state
    world->updateSingleAabb(&body);
  }

  std::unique_ptr<btRigidBody> MakeStatic(btCollisionShape& shape, const Eigen::Isometry3d& X_W, double friction) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, &shape);
    info.m_startWorldTransform = ToBt(X_W);
    info.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(info);
    world->addRigidBody(body.get());
    return body;
  }
};

PhysicsWorld::PhysicsWorld(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q,
                           const PhysicsSettings& settings)
    : impl_(std::make_unique<Impl>(scene, robot)), settings_(settings) {
  SetTimeStep(settings.time_step_s);
  if (!std::isfinite(settings.gripper_speed_mps) || settings.gripper_speed_mps <= 0 ||
      !std::isfinite(settings.gripper_open_speed_mps) || settings.gripper_open_speed_mps <= 0) {
    throw InputError("gripper speeds must be > 0 m/s");
  }
  if (settings.solver_iterations < 1 || settings.solver_iterations > 10000) {
    throw InputError("solver iterations must be 1..10000, got " + std::to_string(settings.solver_iterations));
  }
  if (q.size() != robot.num_positions() || !q.allFinite()) throw InputError("robot positions must be finite, one per joint");
  Impl& s = *impl_;
  s.dispatcher = std::make_unique<btCollisionDispatcher>(&s.collision_configuration);
  s.box_capsule.m_swapped = true;
  s.dispatcher->registerCollisionCreateFunc(CAPSULE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, &s.capsule_box);
  s.dispatcher->registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CAPSULE_SHAPE_PROXYTYPE, &s.box_capsule);
  // Up to 64 rows the direct solve costs less than Gauss-Seidel's iterations on this grasp.
  constexpr int kMaxDirectRows = 64;
  if (settings.direct_contact_solver) {
    auto direct = std::make_unique<DirectContactSolver>(kMaxDirectRows);
    s.direct_solver = direct.get();
    s.solver = std::move(direct);
  } else {
    s.solver = std::make_unique<ConeFrictionSolver<btMultiBodyConstraintSolver>>();
  }
  s.world = std::make_unique<btMultiBodyDynamicsWorld>(s.dispatcher.get(), &s.broadphase, s.solver.get(),
                                                       &s.collision_configuration);
  s.world->setGravity(ToBt(scene.gravity_W));
  s.world->getDispatchInfo().m_deterministicOverlappingPairs = true;
  SetSolverIterations(settings.solver_iterations);
  SetResidualThreshold(settings.residual_threshold);

  constexpr double kRobotFriction = 1.0;
  s.robot = std::make_unique<RobotMultibody>(robot, scene.robot.X_WBase, *s.world, kRobotFriction,
                                             btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  s.robot->SetState(q, Eigen::VectorXd::Zero(q.size()));
  s.hold_q = q;
  applied_efforts_ = Eigen::VectorXd::Zero(q.size());
  s.arm_joint.assign(q.size(), true);

  s.gripper = FindGripper(robot);
  gripper_force_limit_N_ = scene.robot.gripper_force_limit_N;
  if (s.gripper) {
    s.arm_joint[s.gripper->left] = s.arm_joint[s.gripper->right] = false;
    // Both fingers move as one: q_left - q_right = 0 (each q is that finger's distance from the centre).
    s.finger_gear = std::make_unique<btMultiBodyGearConstraint>(
        &s.robot->multibody(), s.gripper->left, &s.robot->multibody(), s.gripper->right, btVector3(0, 0, 0),
        btVector3(0, 0, 0), btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
    s.finger_gear->setGearRatio(-1.0);
    s.finger_gear->setMaxAppliedImpulse(1e3);
    s.world->addMultiBodyConstraint(s.finger_gear.get());
    gripper_command_width_m_ = gripper_width_m();
    finger_reference_q_ = 0.5 * (q(s.gripper->left) + q(s.gripper->right));
    if (settings.direct_contact_solver) s.SetPadSpinningFriction(kRobotFriction);
  }
  if (settings.control == ControlMode::kJointMotors) {
    for (int k = 0; k < robot.num_positions(); ++k) {
      if (!s.arm_joint[k]) continue;
      const double effort = robot.joints()[robot.movable_joints()[k]].limits.effort;
      auto motor = std::make_unique<btMultiBodyJointMotor>(&s.robot->multibody(), k, 0.0,
                                                            effort * settings.time_step_s);
      s.world->addMultiBodyConstraint(motor.get());
      s.motors.push_back(std::move(motor));
    }
  }

  // The ring: a torus of segments with the torus's own mass properties.
  RingShapeOptions ring_options;
  ring_options.segments = settings.ring_segments;
  s.ring_shape = BuildRingCollisionShape(scene.ring, ring_options);
  const RingMassProperties mass = ComputeRingMassProperties(scene.ring, ring_options);
  s.p_RCm = mass.p_RCm_m;
  btCompoundShape& compound = *s.ring_shape.compound;
  for (int i = 0; i < compound.getNumChildShapes(); ++i) {
    btTransform X_CmChild = compound.getChildTransform(i);
    X_CmChild.setOrigin(X_CmChild.getOrigin() - ToBt(s.p_RCm));
    compound.updateChildTransform(i, X_CmChild, /*shouldRecalculateLocalAabb=*/i + 1 == compound.getNumChildShapes());
  }
  s.thrown = scene.game == Game::kPegIntoRing ? SceneBody::kPeg : SceneBody::kRing;
  const bool ring_free = s.thrown == SceneBody::kRing;  // static in peg_into_ring: mass 0
  btRigidBody::btRigidBodyConstructionInfo ring_info(
      ring_free ? mass.mass_kg : 0.0, nullptr, s.ring_shape.compound.get(),
      ring_free ? ToBt(mass.I_principal_kgm2) : btVector3(0, 0, 0));  // the ring frame axes are principal for every profile
  ring_info.m_startWorldTransform = ToBt(scene.ring.X_WRing * Eigen::Translation3d(s.p_RCm));
  ring_info.m_friction = scene.ring.friction;
  ring_info.m_spinningFriction = scene.ring.spinning_friction_m;
  ring_info.m_rollingFriction = scene.ring.rolling_friction_m;
  ring_info.m_linearDamping = 0.0;
  ring_info.m_angularDamping = 0.0;
  s.ring = std::make_unique<btRigidBody>(ring_info);
  if (ring_free) {
    s.ring->setActivationState(DISABLE_DEACTIVATION);
    s.ring->setFlags(0);  // no implicit gyroscopic term: Step turns the body (StartFreeTurn)
    // Positional friction anchors: without them Bullet's velocity-level friction lets a pinched ring
    // creep (measured: 7 mm in 2 s at 5 N grip; 0.03 mm with anchors).
    s.ring->setCollisionFlags(s.ring->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  }
  s.world->addRigidBody(s.ring.get());

  s.peg_shape = std::make_unique<btCylinderShapeZ>(btVector3(scene.peg.radius_m, scene.peg.radius_m,
                                                             scene.peg.length_m / 2));
  if (s.thrown == SceneBody::kPeg) {
    if (!(scene.peg.mass_kg > 0.0)) throw InputError("the thrown peg needs a mass > 0 kg");
    // A solid cylinder about its centre: (3 r² + L²) m / 12 across, r² m / 2 along the axis.
    const double m = scene.peg.mass_kg, r = scene.peg.radius_m, L = scene.peg.length_m;
    const double I_across = m * (3.0 * r * r + L * L) / 12.0;
    btRigidBody::btRigidBodyConstructionInfo peg_info(m, nullptr, s.peg_shape.get(),
                                                      btVector3(I_across, I_across, 0.5 * m * r * r));
    peg_info.m_startWorldTransform = ToBt(scene.peg.X_WCylinder);
    peg_info.m_friction = scene.peg.friction;
    peg_info.m_linearDamping = 0.0;
    peg_info.m_angularDamping = 0.0;
    s.peg = std::make_unique<btRigidBody>(peg_info);
    s.peg->setActivationState(DISABLE_DEACTIVATION);
    s.peg->setFlags(0);  // as the ring's
    // No friction anchors (unlike the ring): anchored to the opening pads, the released peg was
    // dragged sideways for 44 ms (0.3 m/s off the planned release velocity, 5.5 cm landing
    // error); without them it leaves in 6 ms, and the 19 N pinch holds it to 1 mm anyway.
    s.world->addRigidBody(s.peg.get());
  } else {
    s.peg = s.MakeStatic(*s.peg_shape, scene.peg.X_WCylinder, scene.peg.friction);
  }
  s.platform_shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(scene.platform.size_m / 2)));
  s.platform = s.MakeStatic(*s.platform_shape, scene.platform.X_WBox, scene.platform.friction);
  if (scene.ground.enabled) {
    s.ground_shape = std::make_unique<GroundPlaneShape>();
    Eigen::Isometry3d X_WGround = Eigen::Isometry3d::Identity();
    X_WGround.translation() = Eigen::Vector3d(0, 0, scene.ground.height_m);
    s.ground = s.MakeStatic(*s.ground_shape, X_WGround, scene.ground.friction);
  }
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::SetTimeStep(double time_step_s) {
  if (!TimeStepInRange(time_step_s)) {
    throw InputError("time step must be >= " + ShortestText(kMinTimeStep_s) + " and <= " +
                     ShortestText(kMaxTimeStep_s) + " s, got " + ShortestText(time_step_s));
  }
  settings_.time_step_s = time_step_s;
  if (impl_) {
    for (auto& motor : impl_->motors) {
      const int k = motor->getLinkA();
      motor->setMaxAppliedImpulse(impl_->model.joints()[impl_->model.movable_joints()[k]].limits.effort * time_step_s);
    }
  }
}

void PhysicsWorld::SetCheckContactRows(bool check) {
  if (impl_->direct_solver) impl_->direct_solver->set_check_rows(check);
}

PhysicsWorld::ContactRowCheck PhysicsWorld::contact_row_check() const {
  const DirectContactSolver* solver = impl_->direct_solver;
  return solver ? ContactRowCheck{solver->checked_rows(), solver->max_row_difference()} : ContactRowCheck{};
}

void PhysicsWorld::SetSolverIterations(int iterations) {
  if (iterations < 1 || iterations > 10000) {
    throw InputError("solver iterations must be 1..10000, got " + std::to_string(iterations));
  }
  settings_.solver_iterations = iterations;
  impl_->world->getSolverInfo().m_numIterations = iterations;
}

void PhysicsWorld::SetResidualThreshold(double threshold) {
  if (!std::isfinite(threshold) || threshold < 0) throw InputError("residual threshold must be >= 0, got " + Fmt(threshold));
  settings_.residual_threshold = threshold;
  impl_->world->getSolverInfo().m_leastSquaresResidualThreshold = threshold;
}

Eigen::VectorXd PhysicsWorld::q() const { return impl_->robot->q(); }
Eigen::VectorXd PhysicsWorld::qd() const { return impl_->robot->qd(); }
Eigen::Isometry3d PhysicsWorld::LinkPose(int link) const { return impl_->robot->LinkPose(link); }

void PhysicsWorld::SetRobotPositions(const Eigen::VectorXd& q) {
  if (q.size() != impl_->model.num_positions() || !q.allFinite()) {
    throw InputError("robot positions must be finite, one per joint");
  }
  impl_->robot->SetState(q, Eigen::VectorXd::Zero(q.size()));
  impl_->trajectory.reset();
  impl_->hold_q = q;
  if (impl_->gripper) {
    gripper_command_width_m_ = gripper_width_m();
    finger_reference_q_ = 0.5 * (q(impl_->gripper->left) + q(impl_->gripper->right));
  }
}

void PhysicsWorld::HoldArm(const Eigen::VectorXd& q) {
  if (q.size() != impl_->model.num_positions() || !q.allFinite()) throw InputError("hold positions must be finite");
  impl_->trajectory.reset();
  impl_->hold_q = q;
}

void PhysicsWorld::FollowTrajectory(JointTrajectory trajectory) {
  for (const TrajectoryKnot& knot : trajectory.knots()) {
    if (std::isnan(knot.gripper_width_m)) continue;
    if (!impl_->gripper) throw InputError("the trajectory commands a gripper the robot does not have");
    if (knot.gripper_width_m < gripper_min_width_m() - 1e-12 || knot.gripper_width_m > gripper_max_width_m() + 1e-12) {
      throw InputError("trajectory gripper width " + Fmt(knot.gripper_width_m) + " m at t = " + Fmt(knot.t_s) +
                       " s is outside [" + Fmt(gripper_min_width_m()) + ", " + Fmt(gripper_max_width_m()) + "] m");
    }
  }
  // Every reference the controller will sample (at this world's steps from now, and at the knots)
  // must be one the simulation can follow: knots 1e-300 s apart or velocities of 1e300 would be
  // accepted and then fail every later step.
  const double h = settings_.time_step_s;
  const double steps = std::ceil(trajectory.duration_s() / h);
  if (!(steps <= static_cast<double>(kMaxTrajectorySteps))) {
    throw InputError("the trajectory lasts " + ShortestText(trajectory.duration_s()) + " s: more than " +
                     std::to_string(kMaxTrajectorySteps) + " steps of " + ShortestText(h) + " s");
  }
  auto check_reference = [&](double t_s) {
    const JointSample sample = trajectory.Sample(t_s);
    for (int j = 0; j < trajectory.num_joints(); ++j) {
      const double qd = sample.qd(j), qdd = sample.qdd(j);
      const std::string& name = trajectory.joint_names()[static_cast<std::size_t>(j)];
      if (!std::isfinite(sample.q(j)) || !std::isfinite(qd) || !std::isfinite(qdd)) {
        throw InputError("the trajectory's reference for " + name + " is not finite at t = " + ShortestText(t_s) + " s");
      }
      if (std::abs(qd) > kMaxJointSpeed) {
        throw InputError("the trajectory asks " + name + " for a speed of " + ShortestText(std::abs(qd)) +
                         " at t = " + ShortestText(t_s) + " s, beyond the simulation's " + ShortestText(kMaxJointSpeed));
      }
      if (std::abs(qdd) > kMaxJointAcceleration) {
        throw InputError("the trajectory asks " + name + " for an acceleration of " + ShortestText(std::abs(qdd)) +
                         " at t = " + ShortestText(t_s) + " s, beyond " + ShortestText(kMaxJointAcceleration));
      }
    }
  };
  for (const TrajectoryKnot& knot : trajectory.knots()) check_reference(knot.t_s);
  for (double k = 0; k <= steps; ++k) check_reference(trajectory.start_time_s() + k * h);
  // Trajectory time start_time_s() is now.
  impl_->trajectory_start_s = time_s_ - trajectory.start_time_s();
  impl_->trajectory = std::move(trajectory);
}

bool PhysicsWorld::following() const {
  return impl_->trajectory && time_s_ - impl_->trajectory_start_s < impl_->trajectory->end_time_s();
}

Eigen::VectorXd PhysicsWorld::arm_reference_q() const {
  Eigen::VectorXd q_ref = impl_->hold_q;
  if (impl_->trajectory) {
    const JointSample sample = impl_->trajectory->Sample(time_s_ - impl_->trajectory_start_s);
    const auto& indices = impl_->trajectory->q_indices();
    for (std::size_t j = 0; j < indices.size(); ++j) q_ref(indices[j]) = sample.q(static_cast<Eigen::Index>(j));
  }
  return q_ref;
}

// --- Gripper ---

bool PhysicsWorld::has_gripper() const { return impl_->gripper.has_value(); }

double PhysicsWorld::gripper_width_m() const {
  if (!impl_->gripper) return 0.0;
  const Eigen::VectorXd q = impl_->robot->q();
  return impl_->gripper->closed_gap_m + q(impl_->gripper->left) + q(impl_->gripper->right);
}

double PhysicsWorld::gripper_max_width_m() const {
  return impl_->gripper ? impl_->gripper->closed_gap_m + 2 * impl_->gripper->max_travel_m : 0.0;
}
double PhysicsWorld::gripper_min_width_m() const { return impl_->gripper ? impl_->gripper->closed_gap_m : 0.0; }

double PhysicsWorld::gripper_force_N() const {
  if (!impl_->gripper) return 0.0;
  // Closing force: the efforts push each finger towards the centre (negative q).
  return -0.5 * (applied_efforts_(impl_->gripper->left) + applied_efforts_(impl_->gripper->right));
}

void PhysicsWorld::SetGripperForceLimit(double force_N) {
  if (!impl_->gripper) throw InputError("the robot has no gripper (two prismatic finger joints)");
  if (!std::isfinite(force_N) || force_N <= 0 || force_N > impl_->gripper->effort_limit_N) {
    throw InputError("gripper force must be > 0 and <= " + Fmt(impl_->gripper->effort_limit_N) +
                     " N (the fingers' effort limit), got " + Fmt(force_N));
  }
  gripper_force_limit_N_ = force_N;
}

void PhysicsWorld::CommandGripperWidth(double width_m) {
  if (!impl_->gripper) throw InputError("the robot has no gripper (two prismatic finger joints)");
  const double lo = gripper_min_width_m();
  const double hi = gripper_max_width_m();
  if (!std::isfinite(width_m) || width_m < lo - 1e-12 || width_m > hi + 1e-12) {
    throw InputError("gripper width must be within [" + Fmt(lo) + ", " + Fmt(hi) + "] m, got " + Fmt(width_m));
  }
  gripper_command_width_m_ = std::clamp(width_m, lo, hi);
}

// --- Ideal grasp ---

void PhysicsWorld::WeldThrownToLink(int link) {
  Impl& s = *impl_;
  const std::string name = SceneBodyName(s.thrown);
  if (link < 0 || link >= static_cast<int>(s.model.links().size())) {
    throw InputError("no robot link " + std::to_string(link) + " to weld the " + name + " to");
  }
  if (s.weld) throw InputError("the " + name + " is already welded to the robot");
  const int body = s.robot->BodyOfLink(link);
  // Frames: B the link's body frame (Bullet's), C the thrown body's centre-of-mass frame (its body).
  btRigidBody& thrown = s.ThrownBody();
  const Eigen::Isometry3d X_WB = s.robot->LinkPose(link) * s.robot->X_BL(link).inverse();
  const Eigen::Isometry3d X_WC = ToEigen(thrown.getWorldTransform());
  const Eigen::Isometry3d X_BC = X_WB.inverse() * X_WC;
  s.weld = std::make_unique<btMultiBodyFixedConstraint>(
      &s.robot->multibody(), body, &thrown, ToBt(Eigen::Vector3d(X_BC.translation())), btVector3(0, 0, 0),
      ToBt(Eigen::Matrix3d(X_BC.linear())), btMatrix3x3::getIdentity());
  s.weld->setMaxAppliedImpulse(1e6);
  s.world->addMultiBodyConstraint(s.weld.get());
  s.weld_link = link;
  s.X_LWelded = ThrownPoseInLink(link);
  if (s.direct_solver) s.direct_solver->set_iterative_only(true);
}

void PhysicsWorld::ReleaseThrownWeld() {
  Impl& s = *impl_;
  if (!s.weld) return;
  s.world->removeMultiBodyConstraint(s.weld.get());
  s.weld.reset();
  if (s.direct_solver) s.direct_solver->set_iterative_only(false);
}

bool PhysicsWorld::thrown_welded() const { return impl_->weld != nullptr; }

void PhysicsWorld::WeldRingToLink(int link) {
  if (impl_->thrown != SceneBody::kRing) throw InputError("the ring is static in game peg_into_ring: weld the peg");
  WeldThrownToLink(link);
}

Eigen::Isometry3d PhysicsWorld::ThrownPoseInLink(int link) const {
  if (link < 0 || link >= static_cast<int>(impl_->model.links().size())) {
    throw InputError("no robot link " + std::to_string(link));
  }
  // The link from the joint positions after the step, as the body's state is: Bullet's cached
  // link transforms are from the step's collision detection, one step behind.
  return ComputeLinkPose(impl_->model, q(), link, impl_->scene.robot.X_WBase).inverse() * thrown_state().X_WB;
}

Eigen::Isometry3d PhysicsWorld::RingPoseInLink(int link) const {
  if (link < 0 || link >= static_cast<int>(impl_->model.links().size())) {
    throw InputError("no robot link " + std::to_string(link));
  }
  return ComputeLinkPose(impl_->model, q(), link, impl_->scene.robot.X_WBase).inverse() * ring_state().X_WRing;
}

// --- Ring and static bodies ---

RingState PhysicsWorld::ring_state() const {
  RingState state;
  const Eigen::Isometry3d X_WCm = ToEigen(impl_->ring->getWorldTransform());
  state.X_WRing = X_WCm * Eigen::Translation3d(-impl_->p_RCm);
  state.w_WRing = ToEigen(impl_->ring->getAngularVelocity());
  // Velocity of the ring's centre, not of its centre of mass.
  state.v_WRing = ToEigen(impl_->ring->getLinearVelocity()) +
                  state.w_WRing.cross(Eigen::Vector3d(state.X_WRing.translation() - X_WCm.translation()));
  return state;
}

void PhysicsWorld::SetRingState(const RingState& state) {
  CheckFinite(state.X_WRing, "ring");
  CheckVelocity(state.v_WRing, state.w_WRing, "ring");
  if (impl_->thrown != SceneBody::kRing && (!state.v_WRing.isZero(0.0) || !state.w_WRing.isZero(0.0))) {
    throw InputError("the ring is static in game peg_into_ring: it cannot be given a velocity");
  }
  btRigidBody& ring = *impl_->ring;
  const Eigen::Isometry3d X_WCm = state.X_WRing * Eigen::Translation3d(impl_->p_RCm);
  const Eigen::Vector3d v_WCm =
      state.v_WRing + state.w_WRing.cross(Eigen::Vector3d(X_WCm.translation() - state.X_WRing.translation()));
  ring.setWorldTransform(ToBt(X_WCm));
  ring.updateInertiaTensor();  // the solver's world inertia follows the new orientation
  ring.setInterpolationWorldTransform(ring.getWorldTransform());
  ring.setLinearVelocity(ToBt(v_WCm));
  ring.setAngularVelocity(ToBt(state.w_WRing));
  ring.setInterpolationLinearVelocity(ring.getLinearVelocity());
  ring.setInterpolationAngularVelocity(ring.getAngularVelocity());
  ring.clearForces();
  impl_->world->updateSingleAabb(&ring);
}

void PhysicsWorld::SetRingPose(const Eigen::Isometry3d& X_WRing) {
  RingState state = ring_state();
  state.X_WRing = X_WRing;
  SetRingState(state);
}

void PhysicsWorld::SetPegPose(const Eigen::Isometry3d& X_WPeg) {
  CheckFinite(X_WPeg, "peg");
  if (impl_->thrown == SceneBody::kPeg) {
    SetThrownState(BodyState{X_WPeg, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    return;
  }
  impl_->peg->setWorldTransform(ToBt(X_WPeg));
  impl_->world->updateSingleAabb(impl_->peg.get());
}

SceneBody PhysicsWorld::thrown_body() const { return impl_->thrown; }

BodyState PhysicsWorld::thrown_state() const {
  if (impl_->thrown == SceneBody::kRing) {
    const RingState ring = ring_state();
    return BodyState{ring.X_WRing, ring.v_WRing, ring.w_WRing};
  }
  const btRigidBody& peg = *impl_->peg;
  return BodyState{ToEigen(peg.getWorldTransform()), ToEigen(peg.getLinearVelocity()), ToEigen(peg.getAngularVelocity())};
}

void PhysicsWorld::SetThrownState(const BodyState& state) {
  if (impl_->thrown == SceneBody::kRing) {
    SetRingState(RingState{state.X_WB, state.v_WB, state.w_WB});
    return;
  }
  CheckFinite(state.X_WB, "peg");
  CheckVelocity(state.v_WB, state.w_WB, "peg");
  btRigidBody& peg = *impl_->peg;
  peg.setWorldTransform(ToBt(state.X_WB));
  peg.updateInertiaTensor();
  peg.setInterpolationWorldTransform(peg.getWorldTransform());
  peg.setLinearVelocity(ToBt(state.v_WB));
  peg.setAngularVelocity(ToBt(state.w_WB));
  peg.setInterpolationLinearVelocity(peg.getLinearVelocity());
  peg.setInterpolationAngularVelocity(peg.getAngularVelocity());
  peg.clearForces();
  impl_->world->updateSingleAabb(&peg);
}

void PhysicsWorld::SetPlatformPose(const Eigen::Isometry3d& X_WPlatform) {
  CheckFinite(X_WPlatform, "platform");
  impl_->platform->setWorldTransform(ToBt(X_WPlatform));
  impl_->world->updateSingleAabb(impl_->platform.get());
}

void PhysicsWorld::SetFriction(SceneBody body, double friction, std::optional<double> spinning_m,
                               std::optional<double> rolling_m) {
  for (const double value : {friction, spinning_m.value_or(0.0), rolling_m.value_or(0.0)}) {
    if (!std::isfinite(value) || value < 0) throw InputError("friction values must be finite and >= 0, got " + Fmt(value));
  }
  Impl& s = *impl_;
  if (body == SceneBody::kRobot) {
    s.robot->SetFriction(friction, spinning_m.value_or(0.0), rolling_m.value_or(0.0));
    // Unless told otherwise, the pads keep the torsional friction of their contact line.
    if (!spinning_m && settings_.direct_contact_solver) s.SetPadSpinningFriction(friction);
    return;
  }
  btCollisionObject* object = nullptr;
  switch (body) {
    case SceneBody::kRing: object = s.ring.get(); break;
    case SceneBody::kPeg: object = s.peg.get(); break;
    case SceneBody::kPlatform: object = s.platform.get(); break;
    case SceneBody::kGround: object = s.ground.get(); break;
    case SceneBody::kRobot: break;
  }
  if (!object) throw InputError("the scene has no ground (ground.enabled is false)");
  object->setFriction(friction);
  if (spinning_m) object->setSpinningFriction(*spinning_m);
  if (rolling_m) object->setRollingFriction(*rolling_m);
}

ContactCoefficients PhysicsWorld::pad_coefficients() const {
  const Impl& s = *impl_;
  if (!s.gripper) throw InputError("the robot has no gripper");
  const btMultiBodyLinkCollider* collider = s.robot->multibody().getLink(s.gripper->left).m_collider;
  if (!collider) throw InputError("the gripper's finger has no collider");
  return {collider->getFriction(), collider->getSpinningFriction()};
}

ContactCoefficients PhysicsWorld::thrown_coefficients() const {
  const Impl& s = *impl_;
  const btCollisionObject* object = s.thrown == SceneBody::kPeg ? static_cast<const btCollisionObject*>(s.peg.get())
                                                                : static_cast<const btCollisionObject*>(s.ring.get());
  return {object->getFriction(), object->getSpinningFriction()};
}

double PhysicsWorld::gripper_pad_width_m() const { return impl_->gripper ? impl_->gripper->pad_width_m : 0.0; }

// Calls visit(manifold, a, b) for every contact manifold between two of the scene's bodies, in
// the dispatcher's (deterministic) order, until visit returns false.
template <typename Visit>
void ForEachSceneManifold(const PhysicsWorld::Impl& s, Visit visit) {
  btDispatcher* dispatcher = s.world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const auto a = s.BodyOf(manifold->getBody0());
    const auto b = s.BodyOf(manifold->getBody1());
    if (a && b && !visit(*manifold, *a, *b)) return;
  }
}

std::vector<ContactReport> PhysicsWorld::Contacts(std::optional<SceneBody> body) const {
  const Impl& s = *impl_;
  std::vector<ContactReport> reports;
  const double h = settings_.time_step_s;
  ForEachSceneManifold(s, [&](const btPersistentManifold& manifold, SceneBody a, SceneBody b) {
    if (body && a != *body && b != *body) return true;
    for (int p = 0; p < manifold.getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold.getContactPoint(p);
      ContactReport report;
      report.body_a = SceneBodyName(a);
      report.link_a = s.LinkName(manifold.getBody0());
      report.body_b = SceneBodyName(b);
      report.link_b = s.LinkName(manifold.getBody1());
      report.p_W = 0.5 * (ToEigen(point.getPositionWorldOnA()) + ToEigen(point.getPositionWorldOnB()));
      report.normal_W = ToEigen(point.m_normalWorldOnB);
      report.distance_m = point.getDistance();
      report.normal_force_N = point.getAppliedImpulse() / h;
      report.friction_force_W = (point.m_appliedImpulseLateral1 * ToEigen(point.m_lateralFrictionDir1) +
                                 point.m_appliedImpulseLateral2 * ToEigen(point.m_lateralFrictionDir2)) /
                                h;
      report.friction_coefficient = point.m_combinedFriction;
      reports.push_back(std::move(report));
    }
    return true;
  });
  return reports;
}

bool PhysicsWorld::Touches(SceneBody first, SceneBody second) const {
  bool touches = false;
  ForEachSceneManifold(*impl_, [&](const btPersistentManifold& manifold, SceneBody a, SceneBody b) {
    const bool pair = (a == first && b == second) || (b == first && a == second);
    for (int p = 0; pair && p < manifold.getNumContacts(); ++p) {
      touches = touches || manifold.getContactPoint(p).getDistance() <= kTouchDistance_m;
    }
    return !touches;
  });
  return touches;
}

// --- Stepping ---

void PhysicsWorld::Step(int steps) {
  if (steps < 0) throw InputError("step count must be >= 0, got " + std::to_string(steps));
  Impl& s = *impl_;
  const RobotModel& model = s.model;
  const int n = model.num_positions();
  const double h = settings_.time_step_s;
  const double kp = settings_.control_frequency_rad_s * settings_.control_frequency_rad_s;
  const double kd = 2.0 * settings_.control_damping_ratio * settings_.control_frequency_rad_s;
  Eigen::VectorXd q_ref(n), qd_ref(n), qdd_ref(n), qdd_cmd(n), tau(n);
  for (int i = 0; i < steps; ++i) {
    const Eigen::VectorXd q = s.robot->q();
    const Eigen::VectorXd qd = s.robot->qd();
    const BodyState thrown_before = thrown_state();

    // The reference at the start of this step.
    q_ref = s.hold_q;
    qd_ref.setZero();
    qdd_ref.setZero();
    if (s.trajectory) {
      const double t_traj = time_s_ - s.trajectory_start_s;
      const JointSample sample = s.trajectory->Sample(t_traj);
      const auto& indices = s.trajectory->q_indices();
      for (std::size_t j = 0; j < indices.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        q_ref(indices[j]) = sample.q(jj);
        qd_ref(indices[j]) = sample.qd(jj);
        qdd_ref(indices[j]) = sample.qdd(jj);
      }
      if (s.gripper && s.trajectory->has_gripper_commands()) {
        const double width_m = s.trajectory->GripperWidthAt_m(t_traj);
        if (std::isfinite(width_m)) {
          gripper_command_width_m_ = std::clamp(width_m, gripper_min_width_m(), gripper_max_width_m());
        }
      }
      // Past its end the trajectory holds its last point for good.
      if (t_traj >= s.trajectory->end_time_s()) {
        s.hold_q = q_ref;
        s.trajectory.reset();
      }
    }
    // A follower (<mimic>) tracks its leader's reference, whatever was given for it.
    model.ApplyMimic(q_ref);
    model.ApplyMimicToRates(qd_ref);
    model.ApplyMimicToRates(qdd_ref);

    tau.setZero();
    if (settings_.control == ControlMode::kComputedTorque) {
      for (int k = 0; k < n; ++k) {
        qdd_cmd(k) = s.arm_joint[k] ? qdd_ref(k) + kp * (q_ref(k) - q(k)) + kd * (qd_ref(k) - qd(k)) : 0.0;
      }
      tau = s.dynamics.Compute(q, qd, qdd_cmd, s.scene.gravity_W, s.scene.robot.X_WBase);
    } else {
      for (auto& motor : s.motors) {
        const int k = motor->getLinkA();
        motor->setPositionTarget(q_ref(k), kMotorPositionGain);
        motor->setVelocityTarget(qd_ref(k), kMotorVelocityGain);
      }
      // Gravity and inertia of the fingers still need their feed-forward below.
      tau = s.dynamics.Compute(q, qd, Eigen::VectorXd::Zero(n), s.scene.gravity_W, s.scene.robot.X_WBase);
      for (int k = 0; k < n; ++k) {
        if (s.arm_joint[k]) tau(k) = 0.0;
      }
    }
    for (int k = 0; k < n; ++k) {
      if (!s.arm_joint[k]) continue;
      const double effort = model.joints()[model.movable_joints()[k]].limits.effort;
      tau(k) = std::clamp(tau(k), -effort, effort);
    }
    if (s.gripper) {
      // Each finger: a position loop on a reference that moves towards the command at the grasp
      // speed, saturating at the force limit. Blocked by the ring, the reference runs on to the
      // command and the finger squeezes with the full force limit.
      const double q_cmd = 0.5 * (gripper_command_width_m_ - s.gripper->closed_gap_m);
      const double q_finger = 0.5 * (q(s.gripper->left) + q(s.gripper->right));
      if (q_cmd > finger_reference_q_ && finger_reference_q_ < q_finger) finger_reference_q_ = q_finger;
      const double max_close = settings_.gripper_speed_mps * h;
      const double max_open = settings_.gripper_open_speed_mps * h;
      finger_reference_q_ += std::clamp(q_cmd - finger_reference_q_, -max_close, max_open);
      for (const int k : {s.gripper->left, s.gripper->right}) {
        const double force =
            tau(k) + settings_.finger_stiffness_N_per_m * (finger_reference_q_ - q(k)) -
            settings_.finger_damping_Ns_per_m * qd(k);
        tau(k) = std::clamp(force, -gripper_force_limit_N_, gripper_force_limit_N_);
      }
    }
    s.robot->AddJointEfforts(tau);
    std::optional<Impl::FreeTurn> free_turn;
    if (!s.weld) free_turn = s.StartFreeTurn(thrown_before.X_WB.rotation(), h);
    s.world->stepSimulation(h, 0, h);
    if (free_turn) s.FinishFreeTurn(*free_turn, h);

    // Blow-up check: restore the state before this step and say which body failed.
    std::string failure;
    const Eigen::VectorXd q_after = s.robot->q();
    const Eigen::VectorXd qd_after = s.robot->qd();
    const BodyState thrown_after = thrown_state();
    if (!q_after.allFinite() || !qd_after.allFinite() || qd_after.cwiseAbs().maxCoeff() > kMaxJointSpeed) {
      int worst = 0;
      for (int k = 0; k < n; ++k) {
        if (!std::isfinite(qd_after(k)) || !std::isfinite(q_after(k)) ||
            std::abs(qd_after(k)) > std::abs(qd_after(worst))) {
          worst = k;
        }
      }
      failure = "robot joint " + model.joints()[model.movable_joints()[worst]].name + " velocity " +
                Fmt(qd_after(worst)) + " exceeds " + Fmt(kMaxJointSpeed);
    } else if (!thrown_after.X_WB.matrix().allFinite() || !thrown_after.v_WB.allFinite() ||
               !thrown_after.w_WB.allFinite() || thrown_after.v_WB.norm() > kMaxSpeed_mps ||
               thrown_after.w_WB.norm() > kMaxAngularSpeed_radps ||
               thrown_after.X_WB.translation().norm() > kMaxDistance_m) {
      failure = std::string(SceneBodyName(s.thrown)) + " speed " + Fmt(thrown_after.v_WB.norm()) + " m/s at " +
                Fmt(thrown_after.X_WB.translation().norm()) + " m from the origin";
      if (thrown_after.w_WB.norm() > kMaxAngularSpeed_radps) {
        failure += " spinning at " + Fmt(thrown_after.w_WB.norm()) + " rad/s";
      }
      failure += " is absurd (limits " + Fmt(kMaxSpeed_mps) + " m/s, " + Fmt(kMaxDistance_m) + " m, " +
                 Fmt(kMaxAngularSpeed_radps) + " rad/s)";
    }
    if (!failure.empty()) {
      s.robot->SetState(q, qd);
      SetThrownState(thrown_before);
      throw SimulationError("simulation blew up at t = " + Fmt(time_s_ + h) + " s: " + failure +
                            "; stopped, state kept at t = " + Fmt(time_s_) + " s");
    }
    if (s.weld) {
      const Eigen::Isometry3d X_WL = ComputeLinkPose(model, q_after, s.weld_link, s.scene.robot.X_WBase);
      const Eigen::Vector3d p_LB = s.X_LWelded.translation();
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
          ComputeGeometricJacobian(model, q_after, s.weld_link, p_LB, s.scene.robot.X_WBase);
      const Eigen::Matrix<double, 6, 1> V = J * qd_after;
      BodyState held;
      held.X_WB = X_WL * s.X_LWelded;
      held.v_WB = V.head<3>();
      held.w_WB = V.tail<3>();
      SetThrownState(held);
    }
    applied_efforts_ = tau;
    time_s_ += h;
    ++step_count_;
  }
}

}  // namespace ringtoss
