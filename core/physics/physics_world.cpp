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
#include <utility>

#include "core/kinematics/kinematics.h"
#include "core/math/free_rotation.h"
#include "core/physics/air_wrench.h"
#include "core/physics/bullet_convert.h"
#include "core/physics/capsule_box_collision.h"
#include "core/physics/cone_friction_solver.h"
#include "core/physics/direct_contact_solver.h"
#include "core/physics/gripper_joints.h"
#include "core/physics/ring_shape.h"
#include "core/physics/robot_controller.h"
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

// A box, cylinder or sphere as Bullet collides it (its default margins; a cylinder along z).
std::unique_ptr<btCollisionShape> MakeObjectShape(const CollisionShape& shape) {
  switch (shape.type) {
    case ShapeType::kBox: return std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(shape.box_size_m / 2)));
    case ShapeType::kCylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(shape.radius_m, shape.radius_m, shape.length_m / 2));
    case ShapeType::kSphere: return std::make_unique<btSphereShape>(shape.radius_m);
    case ShapeType::kCapsule: break;
  }
  throw InputError(std::string("an object cannot be a ") + ShapeTypeName(shape.type));
}

// A body of the world: its collision shape, its Bullet body and where its frame B lies.
struct WorldBody {
  explicit WorldBody(SceneBody name) : id(std::move(name)) {}
  SceneBody id;
  RingCollisionShape ring_shape;            // the ring's pieces
  std::unique_ptr<btCollisionShape> shape;  // any other body's
  std::unique_ptr<btRigidBody> rigid;
  // The Bullet body's frame is at the centre of mass: p_BCm from B's origin (the dented ring's is
  // off its centre; every other body's B is its centre of mass).
  Eigen::Vector3d p_BCm = Eigen::Vector3d::Zero();
  bool free = false;
};

// How a body's collider touches (Bullet's coefficients).
struct Surface {
  double friction = 1.0;
  double spinning_m = 0.0;
  double rolling_m = 0.0;
};

// Index of the robot among the bodies a collider can belong to (the others are indices of bodies).
constexpr int kRobotIndex = -1;

}  // namespace

struct PhysicsWorld::Impl {
  Impl(const Scene& scene_in, const RobotModel& robot_model)
      : scene(scene_in), model(robot_model), roles(RolesOf(scene.game)), gripper(FindGripper(model)) {}

  Scene scene;
  // A copy: a caller's model may go (the shell's `load` replaces it) while the world lives.
  RobotModel model;
  TossRoles roles;
  std::optional<GripperJoints> gripper;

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
  std::unique_ptr<RobotController> controller;
  std::unique_ptr<btMultiBodyGearConstraint> finger_gear;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::unique_ptr<btMultiBodyFixedConstraint> weld;  // the ideal grasp of the thrown object, while it holds
  // The weld's link and the thrown body's frame in it: after every step the body is put exactly
  // there, moving with the link (the constraint alone, solved at the velocity level, lets it lag
  // tens of micrometres on the throw's arc).
  int weld_link = -1;
  Eigen::Isometry3d X_LWelded = Eigen::Isometry3d::Identity();

  // In the order built: ring, peg, platform, ground (when enabled), the scene's objects.
  std::vector<WorldBody> bodies;
  std::vector<SceneBody> body_ids;
  int thrown = -1;  // index of roles.thrown

  WorldBody& Thrown() { return bodies[static_cast<std::size_t>(thrown)]; }
  const WorldBody& Thrown() const { return bodies[static_cast<std::size_t>(thrown)]; }
  btRigidBody& ThrownBody() { return *Thrown().rigid; }
  // The thrown body as the air sees it; set only when scene.air is on (core/physics/air_wrench.h).
  std::optional<AirBody> thrown_air;
  // Step's scratch, kept so that a step allocates nothing: the free bodies' states before it, their turns.
  std::vector<BodyState> free_before;

  ~Impl() {
    // Bullet objects refer to each other: remove from the world before anything is freed.
    if (finger_gear) world->removeMultiBodyConstraint(finger_gear.get());
    if (weld) world->removeMultiBodyConstraint(weld.get());
    for (auto& motor : motors) world->removeMultiBodyConstraint(motor.get());
    for (WorldBody& body : bodies) {
      if (body.rigid) world->removeRigidBody(body.rigid.get());
    }
    robot.reset();
    world.reset();
  }

  // The joint controller, when it is the one supplying the efforts.
  JointController& Joint() const {
    auto* joint = dynamic_cast<JointController*>(controller.get());
    if (!joint) throw InputError("the robot's controller was replaced: it takes no joint or gripper commands");
    return *joint;
  }

  std::optional<int> IndexOf(const SceneBody& body) const {
    if (body == SceneBody::kRobot) return kRobotIndex;
    for (std::size_t i = 0; i < body_ids.size(); ++i) {
      if (body_ids[i] == body) return static_cast<int>(i);
    }
    return std::nullopt;
  }
  std::string BodyList() const {
    std::string list = SceneBody::kRobot.name();
    for (const SceneBody& id : body_ids) list += ", " + id.name();
    return list;
  }
  int RequireIndex(const SceneBody& body) const {
    if (const auto index = IndexOf(body)) return *index;
    if (body == SceneBody::kGround) throw InputError("the scene has no ground (ground.enabled is false)");
    throw InputError("unknown body " + QuotedWord(body.name()) + " (bodies: " + BodyList() + ")");
  }
  // A body other than the robot.
  WorldBody& Require(const SceneBody& body) {
    const int index = RequireIndex(body);
    if (index == kRobotIndex) throw InputError("the robot's state is its joints' (q, qd), not a body's");
    return bodies[static_cast<std::size_t>(index)];
  }
  const WorldBody& Require(const SceneBody& body) const { return const_cast<Impl*>(this)->Require(body); }

  // The body (index, or kRobotIndex) a collider belongs to.
  std::optional<int> IndexOf(const btCollisionObject* object) const {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (object == bodies[i].rigid.get()) return static_cast<int>(i);
    }
    if (robot->BodyOfCollider(object)) return kRobotIndex;
    return std::nullopt;
  }
  const SceneBody& IdOf(int index) const {
    return index == kRobotIndex ? SceneBody::kRobot : body_ids[static_cast<std::size_t>(index)];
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

  // A free body's rotation as a free rigid body's (free_rotation.h), with Bullet's solver for
  // the contacts. Before the step: the body's ω becomes the one free rotation reaches at the
  // step's end (the gyroscopic change), so the contact impulses are solved on top of it. After:
  // L = L_before + the contacts' angular impulse (Bullet applies it through the inertia at the
  // step's start), the turn is free rotation with that L (not Bullet's turn about the final ω,
  // right only for a sphere), and ω = I_W(R_after)⁻¹·L. Bullet's centre-of-mass translation
  // stands. Without contacts L is exactly conserved.
  struct FreeTurn {
    btRigidBody* body = nullptr;
    Eigen::Matrix3d R_before;
    Eigen::Vector3d L_before_W;
    Eigen::Vector3d w_free_W;  // ω at the step's end without contacts
  };
  std::vector<FreeTurn> turns;  // Step's scratch
  static Eigen::Matrix3d InertiaW(const Eigen::Matrix3d& R, const Eigen::Vector3d& I_B) {
    return R * I_B.asDiagonal() * R.transpose();
  }
  static FreeTurn StartFreeTurn(btRigidBody& body, const Eigen::Matrix3d& R_before, double h) {
    const Eigen::Vector3d I_B = ToEigen(body.getInvInertiaDiagLocal()).cwiseInverse();
    FreeTurn turn{&body, R_before, InertiaW(R_before, I_B) * ToEigen(body.getAngularVelocity()), Eigen::Vector3d::Zero()};
    const Eigen::Matrix3d R_free = RotateFreely(R_before, turn.L_before_W, I_B, h);
    turn.w_free_W = InertiaW(R_free, I_B.cwiseInverse()) * turn.L_before_W;
    body.setAngularVelocity(ToBt(turn.w_free_W));
    return turn;
  }
  void FinishFreeTurn(const FreeTurn& turn, double h) {
    btRigidBody& body = *turn.body;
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

  // Puts the body in the world at X_WB: static without a mass, else a free body with principal
  // moments I_kgm2 along B's axes. Free bodies never sleep and turn as free rigid bodies (Step),
  // not by Bullet's implicit gyroscopic term.
  void AddRigid(WorldBody& body, btCollisionShape& shape, double mass_kg, const Eigen::Vector3d& I_kgm2,
                const Eigen::Isometry3d& X_WB, const Surface& surface) {
    body.free = mass_kg > 0.0;
    btRigidBody::btRigidBodyConstructionInfo info(body.free ? mass_kg : 0.0, nullptr, &shape,
                                                  body.free ? ToBt(I_kgm2) : btVector3(0, 0, 0));
    info.m_startWorldTransform = ToBt(X_WB * Eigen::Translation3d(body.p_BCm));
    info.m_friction = surface.friction;
    info.m_spinningFriction = surface.spinning_m;
    info.m_rollingFriction = surface.rolling_m;
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    body.rigid = std::make_unique<btRigidBody>(info);
    if (body.free) {
      body.rigid->setActivationState(DISABLE_DEACTIVATION);
      body.rigid->setFlags(0);
    }
    world->addRigidBody(body.rigid.get());
  }

  WorldBody& NewBody(const SceneBody& id) {
    bodies.emplace_back(id);
    body_ids.push_back(id);
    return bodies.back();
  }

  BodyState StateOf(const WorldBody& body) const {
    const btRigidBody& rigid = *body.rigid;
    const Eigen::Isometry3d X_WCm = ToEigen(rigid.getWorldTransform());
    BodyState state;
    state.X_WB = X_WCm * Eigen::Translation3d(-body.p_BCm);
    state.w_WB = ToEigen(rigid.getAngularVelocity());
    // Velocity of B's origin, not of the centre of mass.
    state.v_WB = ToEigen(rigid.getLinearVelocity()) +
                 state.w_WB.cross(Eigen::Vector3d(state.X_WB.translation() - X_WCm.translation()));
    return state;
  }

  void SetStateOf(WorldBody& body, const BodyState& state) {
    const char* what = body.id.name().c_str();
    CheckFinite(state.X_WB, what);
    CheckVelocity(state.v_WB, state.w_WB, what);
    btRigidBody& rigid = *body.rigid;
    const Eigen::Isometry3d X_WCm = state.X_WB * Eigen::Translation3d(body.p_BCm);
    if (!body.free) {
      if (!state.v_WB.isZero(0.0) || !state.w_WB.isZero(0.0)) {
        throw InputError("the " + body.id.name() + " is static" +
                         (body.id == roles.target ? " (the target of game " + std::string(GameName(scene.game)) + ")"
                                                  : std::string()) +
                         ": it cannot be given a velocity");
      }
      rigid.setWorldTransform(ToBt(X_WCm));
      world->updateSingleAabb(&rigid);
      return;
    }
    const Eigen::Vector3d v_WCm =
        state.v_WB + state.w_WB.cross(Eigen::Vector3d(X_WCm.translation() - state.X_WB.translation()));
    rigid.setWorldTransform(ToBt(X_WCm));
    rigid.updateInertiaTensor();  // the solver's world inertia follows the new orientation
    rigid.setInterpolationWorldTransform(rigid.getWorldTransform());
    rigid.setLinearVelocity(ToBt(v_WCm));
    rigid.setAngularVelocity(ToBt(state.w_WB));
    rigid.setInterpolationLinearVelocity(rigid.getLinearVelocity());
    rigid.setInterpolationAngularVelocity(rigid.getAngularVelocity());
    rigid.clearForces();
    world->updateSingleAabb(&rigid);
  }

  // The scene's bodies, in a fixed order (Bullet's results depend on it).
  void BuildBodies(const PhysicsSettings& settings) {
    bodies.reserve(4 + scene.objects.size());  // WorldBody moves, but Bullet keeps no pointer to it
    RingShapeOptions ring_options;
    ring_options.segments = settings.ring_segments;
    {
      // The ring: a torus of segments with the torus's own mass properties; the ring frame axes
      // are principal for every profile.
      WorldBody& ring = NewBody(SceneBody::kRing);
      ring.ring_shape = BuildRingCollisionShape(scene.ring, ring_options);
      const RingMassProperties mass = ComputeRingMassProperties(scene.ring, ring_options);
      ring.p_BCm = mass.p_RCm_m;
      btCompoundShape& compound = *ring.ring_shape.compound;
      for (int i = 0; i < compound.getNumChildShapes(); ++i) {
        btTransform X_CmChild = compound.getChildTransform(i);
        X_CmChild.setOrigin(X_CmChild.getOrigin() - ToBt(ring.p_BCm));
        compound.updateChildTransform(i, X_CmChild, /*shouldRecalculateLocalAabb=*/i + 1 == compound.getNumChildShapes());
      }
      const bool thrown_ring = roles.thrown == ring.id;  // else static
      AddRigid(ring, compound, thrown_ring ? mass.mass_kg : 0.0, mass.I_principal_kgm2, scene.ring.X_WRing,
               {scene.ring.friction, scene.ring.spinning_friction_m, scene.ring.rolling_friction_m});
      // Positional friction anchors: without them Bullet's velocity-level friction lets a pinched
      // ring creep (measured: 7 mm in 2 s at 5 N grip; 0.03 mm with anchors).
      if (ring.free) {
        ring.rigid->setCollisionFlags(ring.rigid->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
      }
    }
    {
      // The peg: static, unless thrown. No friction anchors (unlike the ring): anchored to the
      // opening pads, the released peg was dragged sideways for 44 ms (0.3 m/s off the planned
      // release velocity, 5.5 cm landing error); without them it leaves in 6 ms, and the 19 N
      // pinch holds it to 1 mm anyway.
      WorldBody& peg = NewBody(SceneBody::kPeg);
      const bool thrown_peg = roles.thrown == peg.id;
      if (thrown_peg && !(scene.peg.mass_kg > 0.0)) throw InputError("the thrown peg needs a mass > 0 kg");
      ObjectSpec cylinder;
      cylinder.shape.type = ShapeType::kCylinder;
      cylinder.shape.radius_m = scene.peg.radius_m;
      cylinder.shape.length_m = scene.peg.length_m;
      cylinder.mass_kg = thrown_peg ? scene.peg.mass_kg : 0.0;
      peg.shape = MakeObjectShape(cylinder.shape);
      AddRigid(peg, *peg.shape, cylinder.mass_kg, ObjectPrincipalInertia(cylinder), scene.peg.X_WCylinder,
               {scene.peg.friction});
    }
    {
      WorldBody& platform = NewBody(SceneBody::kPlatform);
      CollisionShape box;
      box.box_size_m = scene.platform.size_m;
      platform.shape = MakeObjectShape(box);
      AddRigid(platform, *platform.shape, 0.0, Eigen::Vector3d::Zero(), scene.platform.X_WBox,
               {scene.platform.friction});
    }
    if (scene.ground.enabled) {
      WorldBody& ground = NewBody(SceneBody::kGround);
      ground.shape = std::make_unique<GroundPlaneShape>();
      Eigen::Isometry3d X_WGround = Eigen::Isometry3d::Identity();
      X_WGround.translation() = Eigen::Vector3d(0, 0, scene.ground.height_m);
      AddRigid(ground, *ground.shape, 0.0, Eigen::Vector3d::Zero(), X_WGround, {scene.ground.friction});
    }
    for (const ObjectSpec& object : scene.objects) {
      WorldBody& body = NewBody(SceneBody(object.name));
      body.shape = MakeObjectShape(object.shape);
      AddRigid(body, *body.shape, object.mass_kg, ObjectPrincipalInertia(object), object.X_WObject,
               {object.friction});
    }
    thrown = *IndexOf(roles.thrown);
    if (scene.air.enabled) {
      ValidateAirSettings(scene.air);
      thrown_air = ThrownAirBody(scene, roles, ring_options);
    }
  }
};

PhysicsWorld::PhysicsWorld(const Scene& scene, const RobotModel& robot_model, const Eigen::VectorXd& q,
                           const PhysicsSettings& settings)
    : settings_(settings) {
  CheckSimulationSettings(scene.simulation);
  if (settings.solver_iterations < 1 || settings.solver_iterations > 10000) {
    throw InputError("solver iterations must be 1..10000, got " + std::to_string(settings.solver_iterations));
  }
  if (q.size() != robot_model.num_positions() || !q.allFinite()) {
    throw InputError("robot positions must be finite, one per joint");
  }
  impl_ = std::make_unique<Impl>(scene, robot_model);
  Impl& s = *impl_;
  const RobotModel& robot = s.model;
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
  applied_efforts_ = Eigen::VectorXd::Zero(q.size());
  const ControllerGains gains{settings.control,
                              settings.control_frequency_rad_s,
                              settings.control_damping_ratio,
                              settings.finger_stiffness_N_per_m,
                              settings.finger_damping_Ns_per_m,
                              scene.simulation.gripper_speed_mps,
                              scene.simulation.gripper_open_speed_mps};
  s.controller = std::make_unique<JointController>(robot, scene.robot.X_WBase, scene.gravity_W, gains,
                                                   scene.robot.gripper_force_limit_N, q);
  if (const auto& gripper = s.gripper) {
    // Both fingers move as one: q_left - q_right = 0 (each q is that finger's distance from the centre).
    s.finger_gear = std::make_unique<btMultiBodyGearConstraint>(
        &s.robot->multibody(), gripper->left, &s.robot->multibody(), gripper->right, btVector3(0, 0, 0),
        btVector3(0, 0, 0), btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
    s.finger_gear->setGearRatio(-1.0);
    s.finger_gear->setMaxAppliedImpulse(1e3);
    s.world->addMultiBodyConstraint(s.finger_gear.get());
    if (settings.direct_contact_solver) s.SetPadSpinningFriction(kRobotFriction);
  }
  if (settings.control == ControlMode::kJointMotors) {
    for (int k = 0; k < robot.num_positions(); ++k) {
      if (!s.Joint().arm_joints()[k]) continue;
      const double effort = robot.joints()[robot.movable_joints()[k]].limits.effort;
      auto motor = std::make_unique<btMultiBodyJointMotor>(&s.robot->multibody(), k, 0.0,
                                                            effort * scene.simulation.time_step_s);
      s.world->addMultiBodyConstraint(motor.get());
      s.motors.push_back(std::move(motor));
    }
  }

  s.BuildBodies(settings);
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::SetTimeStep(double time_step_s) {
  SimulationSettings simulation = impl_->scene.simulation;
  simulation.time_step_s = time_step_s;
  CheckSimulationSettings(simulation);
  impl_->scene.simulation = simulation;
  for (auto& motor : impl_->motors) {
    const int k = motor->getLinkA();
    motor->setMaxAppliedImpulse(impl_->model.joints()[impl_->model.movable_joints()[k]].limits.effort * time_step_s);
  }
}

const SimulationSettings& PhysicsWorld::simulation() const { return impl_->scene.simulation; }
const TossRoles& PhysicsWorld::roles() const { return impl_->roles; }
const RobotController& PhysicsWorld::controller() const { return *impl_->controller; }

void PhysicsWorld::SetController(std::unique_ptr<RobotController> controller) {
  if (!controller) throw InputError("no controller given");
  Impl& s = *impl_;
  for (auto& motor : s.motors) s.world->removeMultiBodyConstraint(motor.get());
  s.motors.clear();
  s.controller = std::move(controller);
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
  impl_->controller->Reset(q);
}

void PhysicsWorld::HoldArm(const Eigen::VectorXd& q) {
  if (q.size() != impl_->model.num_positions() || !q.allFinite()) throw InputError("hold positions must be finite");
  impl_->Joint().Hold(q);
}

void PhysicsWorld::FollowTrajectory(JointTrajectory trajectory) {
  impl_->Joint().Follow(std::move(trajectory), time_s_, time_step_s());
}

bool PhysicsWorld::following() const { return impl_->Joint().following(time_s_); }
Eigen::VectorXd PhysicsWorld::arm_reference_q() const { return impl_->Joint().arm_reference_q(time_s_); }

// --- Gripper ---

bool PhysicsWorld::has_gripper() const { return impl_->gripper.has_value(); }

double PhysicsWorld::gripper_width_m() const {
  const auto& gripper = impl_->gripper;
  return gripper ? gripper->width_m(impl_->robot->q()) : 0.0;
}

double PhysicsWorld::gripper_max_width_m() const {
  return impl_->gripper ? impl_->gripper->max_width_m() : 0.0;
}
double PhysicsWorld::gripper_min_width_m() const { return impl_->gripper ? impl_->gripper->min_width_m() : 0.0; }
double PhysicsWorld::gripper_force_limit_N() const { return impl_->Joint().gripper_force_limit_N(); }
double PhysicsWorld::gripper_command_width_m() const { return impl_->Joint().gripper_command_width_m(); }

double PhysicsWorld::gripper_force_N() const {
  const auto& gripper = impl_->gripper;
  if (!gripper) return 0.0;
  // Closing force: the efforts push each finger towards the centre (negative q).
  return -0.5 * (applied_efforts_(gripper->left) + applied_efforts_(gripper->right));
}

void PhysicsWorld::SetGripperForceLimit(double force_N) { impl_->Joint().SetGripperForceLimit(force_N); }
void PhysicsWorld::CommandGripperWidth(double width_m) { impl_->Joint().CommandGripperWidth(width_m); }

// --- Ideal grasp ---

void PhysicsWorld::WeldThrownToLink(int link) {
  Impl& s = *impl_;
  const std::string& name = s.roles.thrown.name();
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

Eigen::Isometry3d PhysicsWorld::ThrownPoseInLink(int link) const {
  if (link < 0 || link >= static_cast<int>(impl_->model.links().size())) {
    throw InputError("no robot link " + std::to_string(link));
  }
  // The link from the joint positions after the step, as the body's state is: Bullet's cached
  // link transforms are from the step's collision detection, one step behind.
  return ComputeLinkPose(impl_->model, q(), link, impl_->scene.robot.X_WBase).inverse() *
         impl_->StateOf(impl_->Thrown()).X_WB;
}

// --- Bodies ---

const std::vector<SceneBody>& PhysicsWorld::bodies() const { return impl_->body_ids; }

SceneBody PhysicsWorld::FindBody(const std::string& name) const {
  const SceneBody body(name);
  impl_->RequireIndex(body);
  return body;
}

bool PhysicsWorld::is_free(const SceneBody& body) const { return impl_->Require(body).free; }

BodyState PhysicsWorld::body_state(const SceneBody& body) const { return impl_->StateOf(impl_->Require(body)); }

void PhysicsWorld::SetBodyState(const SceneBody& body, const BodyState& state) {
  impl_->SetStateOf(impl_->Require(body), state);
}

void PhysicsWorld::SetBodyPose(const SceneBody& body, const Eigen::Isometry3d& X_WB) {
  WorldBody& b = impl_->Require(body);
  BodyState state = impl_->StateOf(b);
  state.X_WB = X_WB;
  impl_->SetStateOf(b, state);
}

void PhysicsWorld::SetFriction(const SceneBody& body, double friction, std::optional<double> spinning_m,
                               std::optional<double> rolling_m) {
  for (const double value : {friction, spinning_m.value_or(0.0), rolling_m.value_or(0.0)}) {
    if (!std::isfinite(value) || value < 0) throw InputError("friction values must be finite and >= 0, got " + Fmt(value));
  }
  Impl& s = *impl_;
  if (s.RequireIndex(body) == kRobotIndex) {
    s.robot->SetFriction(friction, spinning_m.value_or(0.0), rolling_m.value_or(0.0));
    // Unless told otherwise, the pads keep the torsional friction of their contact line.
    if (!spinning_m && settings_.direct_contact_solver) s.SetPadSpinningFriction(friction);
    return;
  }
  btCollisionObject& object = *s.Require(body).rigid;
  object.setFriction(friction);
  if (spinning_m) object.setSpinningFriction(*spinning_m);
  if (rolling_m) object.setRollingFriction(*rolling_m);
}

ContactCoefficients PhysicsWorld::pad_coefficients() const {
  const Impl& s = *impl_;
  if (!s.gripper) throw InputError("the robot has no gripper");
  const btMultiBodyLinkCollider* collider = s.robot->multibody().getLink(s.gripper->left).m_collider;
  if (!collider) throw InputError("the gripper's finger has no collider");
  return {collider->getFriction(), collider->getSpinningFriction()};
}

ContactCoefficients PhysicsWorld::coefficients(const SceneBody& body) const {
  const btCollisionObject& object = *impl_->Require(body).rigid;
  return {object.getFriction(), object.getSpinningFriction()};
}

double PhysicsWorld::gripper_pad_width_m() const { return impl_->gripper ? impl_->gripper->pad_width_m : 0.0; }

// Calls visit(manifold, a, b) for every contact manifold between two of the scene's bodies, in
// the dispatcher's (deterministic) order, until visit returns false.
template <typename Visit>
void ForEachSceneManifold(const PhysicsWorld::Impl& s, Visit visit) {
  btDispatcher* dispatcher = s.world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const auto a = s.IndexOf(manifold->getBody0());
    const auto b = s.IndexOf(manifold->getBody1());
    if (a && b && !visit(*manifold, *a, *b)) return;
  }
}

std::vector<ContactReport> PhysicsWorld::Contacts(const std::optional<SceneBody>& body) const {
  const Impl& s = *impl_;
  const std::optional<int> only = body ? std::optional<int>(s.RequireIndex(*body)) : std::nullopt;
  std::vector<ContactReport> reports;
  const double h = time_step_s();
  ForEachSceneManifold(s, [&](const btPersistentManifold& manifold, int a, int b) {
    if (only && a != *only && b != *only) return true;
    for (int p = 0; p < manifold.getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold.getContactPoint(p);
      ContactReport report;
      report.body_a = s.IdOf(a).name();
      report.link_a = s.LinkName(manifold.getBody0());
      report.body_b = s.IdOf(b).name();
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

bool PhysicsWorld::Touches(const SceneBody& first_body, const SceneBody& second_body) const {
  // A body the world does not have (the ground when disabled) touches nothing.
  const auto first = impl_->IndexOf(first_body), second = impl_->IndexOf(second_body);
  if (!first || !second) return false;
  bool touches = false;
  ForEachSceneManifold(*impl_, [&](const btPersistentManifold& manifold, int a, int b) {
    const bool pair = (a == *first && b == *second) || (b == *first && a == *second);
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
  const double h = time_step_s();
  std::vector<BodyState>& free_before = s.free_before;
  std::vector<Impl::FreeTurn>& turns = s.turns;
  for (int i = 0; i < steps; ++i) {
    const Eigen::VectorXd q = s.robot->q();
    const Eigen::VectorXd qd = s.robot->qd();
    free_before.clear();
    for (const WorldBody& body : s.bodies) {
      if (body.free) free_before.push_back(s.StateOf(body));
    }
    const Eigen::VectorXd& tau = s.controller->Efforts(q, qd, time_s_, h);
    if (!s.motors.empty()) {
      const JointController& joint = s.Joint();
      for (auto& motor : s.motors) {
        const int k = motor->getLinkA();
        motor->setPositionTarget(joint.q_reference()(k), kMotorPositionGain);
        motor->setVelocityTarget(joint.qd_reference()(k), kMotorVelocityGain);
      }
    }
    if (tau.size() != n || !tau.allFinite()) {
      throw SimulationError("the robot's controller gave " + std::to_string(tau.size()) +
                            " efforts, not one finite value per joint (" + std::to_string(n) + ")");
    }
    s.robot->AddJointEfforts(tau);
    // The air acts on the thrown body flying or held (a force like gravity; the grasp carries it).
    // Before the free turn, which overwrites ω; stepSimulation clears the forces after the step.
    if (s.thrown_air) ApplyAirWrench(s.ThrownBody(), s.scene.air, *s.thrown_air, s.scene.gravity_W);
    turns.clear();
    std::size_t k_free = 0;
    for (std::size_t b = 0; b < s.bodies.size(); ++b) {
      if (!s.bodies[b].free) continue;
      const Eigen::Matrix3d R_before = free_before[k_free++].X_WB.rotation();
      if (s.weld && static_cast<int>(b) == s.thrown) continue;  // the weld carries it
      turns.push_back(Impl::StartFreeTurn(*s.bodies[b].rigid, R_before, h));
    }
    s.world->stepSimulation(h, 0, h);
    for (const Impl::FreeTurn& turn : turns) s.FinishFreeTurn(turn, h);

    // Blow-up check: restore the state before this step and say which body failed.
    std::string failure;
    const Eigen::VectorXd q_after = s.robot->q();
    const Eigen::VectorXd qd_after = s.robot->qd();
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
    }
    // The thrown body first: its failure is the one reported.
    for (int c = -1; c < static_cast<int>(s.bodies.size()) && failure.empty(); ++c) {
      if (c == s.thrown) continue;
      const WorldBody* body = c < 0 ? &s.Thrown() : &s.bodies[static_cast<std::size_t>(c)];
      if (!body->free) continue;
      const BodyState after = s.StateOf(*body);
      if (after.X_WB.matrix().allFinite() && after.v_WB.allFinite() && after.w_WB.allFinite() &&
          after.v_WB.norm() <= kMaxSpeed_mps && after.w_WB.norm() <= kMaxAngularSpeed_radps &&
          after.X_WB.translation().norm() <= kMaxDistance_m) {
        continue;
      }
      failure = body->id.name() + " speed " + Fmt(after.v_WB.norm()) + " m/s at " +
                Fmt(after.X_WB.translation().norm()) + " m from the origin";
      if (after.w_WB.norm() > kMaxAngularSpeed_radps) failure += " spinning at " + Fmt(after.w_WB.norm()) + " rad/s";
      failure += " is absurd (limits " + Fmt(kMaxSpeed_mps) + " m/s, " + Fmt(kMaxDistance_m) + " m, " +
                 Fmt(kMaxAngularSpeed_radps) + " rad/s)";
    }
    if (!failure.empty()) {
      s.robot->SetState(q, qd);
      k_free = 0;
      for (WorldBody& body : s.bodies) {
        if (body.free) s.SetStateOf(body, free_before[k_free++]);
      }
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
      s.SetStateOf(s.Thrown(), held);
    }
    applied_efforts_ = tau;
    time_s_ += h;
    ++step_count_;
  }
}

}  // namespace ringtoss
