#include "core/physics/robot_multibody.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/bullet_convert.h"

namespace ringtoss {
namespace {

// Bullet needs a positive mass and inertia on every moving body.
constexpr double kMinMass_kg = 1e-6;
constexpr double kMinInertia_kgm2 = 1e-9;
// Collision margin of the robot's primitives: small next to the 12 mm finger pads.
constexpr double kCollisionMargin_m = 0.001;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Inertia about a point displaced by p from the centre of mass (parallel-axis theorem:
// I + m(|p|² 1 − p pᵀ), and Skew(p)² = p pᵀ − |p|² 1).
Eigen::Matrix3d ShiftInertia(const Eigen::Matrix3d& I_Cm, double mass, const Eigen::Vector3d& p) {
  return I_Cm - mass * Skew(p) * Skew(p);
}

std::unique_ptr<btCollisionShape> MakeShape(const CollisionShape& shape) {
  std::unique_ptr<btCollisionShape> out;
  switch (shape.type) {
    case ShapeType::kBox: out = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(shape.box_size_m / 2))); break;
    case ShapeType::kCylinder:
      out = std::make_unique<btCylinderShapeZ>(btVector3(shape.radius_m, shape.radius_m, shape.length_m / 2));
      break;
    case ShapeType::kSphere: out = std::make_unique<btSphereShape>(shape.radius_m); break;
    case ShapeType::kCapsule: out = std::make_unique<btCapsuleShapeZ>(shape.radius_m, shape.length_m); break;
  }
  // Box and cylinder keep their outer extents when the margin changes; sphere and capsule are all margin.
  if (shape.type == ShapeType::kBox || shape.type == ShapeType::kCylinder) out->setMargin(kCollisionMargin_m);
  return out;
}

// A joint limit that sits out steps in which its joint is within kLimitSlack_m of the limit or
// inside it. Bullet 3.24 builds a row (two O(dofs) passes over the multibody) for a joint exactly at
// its limit even when nothing pushes it there: the open fingers rest exactly at their upper limit,
// and those two rows were ~20 % of a free-flight step. Beyond the slack it is Bullet's limit.
constexpr double kLimitSlack = 1e-9;  // rad or m
class SlackJointLimit : public btMultiBodyJointLimitConstraint {
 public:
  using btMultiBodyJointLimitConstraint::btMultiBodyJointLimitConstraint;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const double q = m_bodyA->getJointPos(m_linkA);
    if (q - m_lowerBound > -kLimitSlack && m_upperBound - q > -kLimitSlack) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }
};

}  // namespace

RobotMultibody::RobotMultibody(const RobotModel& model, const Eigen::Isometry3d& X_WBase,
                               btMultiBodyDynamicsWorld& world, double friction, int collision_group,
                               int collision_mask)
    : model_(model), world_(world) {
  const int num_links = static_cast<int>(model.links().size());
  const int num_bodies = model.num_positions();
  body_of_link_.assign(num_links, -1);
  primary_link_.assign(num_bodies, -1);
  std::vector<Eigen::Isometry3d> X_LbL(num_links, Eigen::Isometry3d::Identity());  // link in its primary link

  // Which body each link rides on, and where: the compiled model's (body k moves q entry k).
  const MultibodyModel& bodies = model.multibody();
  for (int l = 0; l < num_links; ++l) {
    const LinkIndex link(l);
    body_of_link_[l] = bodies.body_of_link(link).value;
    X_LbL[l] = bodies.X_BL(link);
    if (body_of_link_[l] >= 0 && bodies.is_body_frame(link)) primary_link_[body_of_link_[l]] = l;
  }

  // Merge the inertials of each body in its primary link's frame.
  inertias_.assign(num_bodies + 1, MergedBodyInertia{});
  std::vector<Eigen::Vector3d> first_moment(num_bodies + 1, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> I_Lbo(num_bodies + 1, Eigen::Matrix3d::Zero());  // about Lb's origin
  for (int l = 0; l < num_links; ++l) {
    const auto& inertial = model.links()[l].inertial;
    if (!inertial || inertial->mass_kg <= 0) continue;
    const int b = body_of_link_[l] + 1;
    const Eigen::Isometry3d X_LbCm = X_LbL[l] * inertial->X_LCm;
    const Eigen::Matrix3d I_Cm_Lb = X_LbCm.rotation() * inertial->I_Cm_kgm2 * X_LbCm.rotation().transpose();
    inertias_[b].mass_kg += inertial->mass_kg;
    first_moment[b] += inertial->mass_kg * X_LbCm.translation();
    I_Lbo[b] += ShiftInertia(I_Cm_Lb, inertial->mass_kg, X_LbCm.translation());
  }
  // Body frames: at the centre of mass, along the principal axes.
  std::vector<Eigen::Isometry3d> X_LbB(num_bodies + 1, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Vector3d> principal(num_bodies + 1, Eigen::Vector3d::Constant(kMinInertia_kgm2));
  for (int b = 0; b <= num_bodies; ++b) {
    MergedBodyInertia& body = inertias_[b];
    if (body.mass_kg <= 0) {
      body.mass_kg = kMinMass_kg;
      continue;
    }
    body.p_LbCm = first_moment[b] / body.mass_kg;
    // Back from Lb's origin to the centre of mass: subtract the parallel-axis term.
    body.I_Cm_Lb = I_Lbo[b] + body.mass_kg * Skew(body.p_LbCm) * Skew(body.p_LbCm);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (body.I_Cm_Lb + body.I_Cm_Lb.transpose()));
    Eigen::Matrix3d R_LbB = eigen.eigenvectors();
    if (R_LbB.determinant() < 0) R_LbB.col(2) *= -1.0;
    X_LbB[b].linear() = R_LbB;
    X_LbB[b].translation() = body.p_LbCm;
    principal[b] = eigen.eigenvalues().cwiseMax(kMinInertia_kgm2);
  }
  X_BL_.assign(num_links, Eigen::Isometry3d::Identity());
  for (int l = 0; l < num_links; ++l) X_BL_[l] = X_LbB[body_of_link_[l] + 1].inverse() * X_LbL[l];

  multibody_ = std::make_unique<btMultiBody>(num_bodies, inertias_[0].mass_kg, ToBt(principal[0]),
                                             /*fixedBase=*/true, /*canSleep=*/false);
  for (int k = 0; k < num_bodies; ++k) {
    const Joint& joint = model.joints()[model.movable_joints()[k]];
    const int parent_body = body_of_link_[joint.parent_link];
    const int child_link = joint.child_link;
    const Eigen::Isometry3d X_PJ = X_BL_[joint.parent_link] * joint.X_PJ;  // joint frame in the parent body
    const Eigen::Isometry3d& X_CJ = X_BL_[child_link];                      // the child link frame is J
    const Eigen::Isometry3d X_PC = X_PJ * X_CJ.inverse();
    const btQuaternion rot_parent_to_this = ToBtQuaternion(X_PC.rotation().transpose());
    const btVector3 axis_C = ToBt(Eigen::Vector3d(X_CJ.rotation() * joint.axis_J));
    const btVector3 parent_com_to_pivot_P = ToBt(Eigen::Vector3d(X_PJ.translation()));
    const btVector3 pivot_to_com_C = ToBt(Eigen::Vector3d(-X_CJ.translation()));
    const double mass = inertias_[k + 1].mass_kg;
    if (joint.type == JointType::kPrismatic) {
      multibody_->setupPrismatic(k, mass, ToBt(principal[k + 1]), parent_body, rot_parent_to_this, axis_C,
                                 parent_com_to_pivot_P, pivot_to_com_C, /*disableParentCollision=*/true);
    } else {
      multibody_->setupRevolute(k, mass, ToBt(principal[k + 1]), parent_body, rot_parent_to_this, axis_C,
                                parent_com_to_pivot_P, pivot_to_com_C, /*disableParentCollision=*/true);
    }
    multibody_->getLink(k).m_jointName = joint.name.c_str();
  }
  multibody_->finalizeMultiDof();
  multibody_->setBaseWorldTransform(ToBt(X_WBase * X_BL_[model.root_link()].inverse()));
  // No hidden damping: btMultiBody defaults to 0.04 (the URDF carries none).
  multibody_->setLinearDamping(0.0);
  multibody_->setAngularDamping(0.0);
  multibody_->setHasSelfCollision(false);
  multibody_->setUseGyroTerm(true);
  world_.addMultiBody(multibody_.get(), collision_group, collision_mask);

  // Colliders: every body gets one, holding the primitives of all its links.
  for (int b = -1; b < num_bodies; ++b) {
    std::vector<int> links;
    for (int l = 0; l < num_links; ++l) {
      if (body_of_link_[l] == b && !model.links()[l].collisions.empty()) links.push_back(l);
    }
    if (links.empty()) continue;
    btMultiBodyLinkCollider* collider = MakeCollider(b, links);
    collider->setFriction(friction);
    if (b < 0) {
      // The fixed base never moves: as a static object it skips the static scenery (its foot
      // sits in the ground; that zero-force contact kept the solver from ever exiting early).
      multibody_->setBaseCollider(collider);
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world_.addCollisionObject(collider, btBroadphaseProxy::StaticFilter,
                                collision_mask & ~btBroadphaseProxy::StaticFilter);
    } else {
      multibody_->getLink(b).m_collider = collider;
      world_.addCollisionObject(collider, collision_group, collision_mask);
    }
  }

  for (int k = 0; k < num_bodies; ++k) {
    const Joint& joint = model.joints()[model.movable_joints()[k]];
    if (joint.type == JointType::kContinuous) continue;
    auto limit = std::make_unique<SlackJointLimit>(multibody_.get(), k, joint.limits.lower,
                                                                   joint.limits.upper);
    world_.addMultiBodyConstraint(limit.get());
    limits_.push_back(std::move(limit));
  }
  SetState(Eigen::VectorXd::Zero(num_bodies), Eigen::VectorXd::Zero(num_bodies));
}

RobotMultibody::~RobotMultibody() {
  for (auto& limit : limits_) world_.removeMultiBodyConstraint(limit.get());
  for (auto& collider : colliders_) world_.removeCollisionObject(collider.get());
  world_.removeMultiBody(multibody_.get());
}

btMultiBodyLinkCollider* RobotMultibody::MakeCollider(int body, const std::vector<int>& links) {
  auto compound = std::make_unique<btCompoundShape>();
  for (const int l : links) {
    for (const CollisionShape& shape : model_.links()[l].collisions) {
      shapes_.push_back(MakeShape(shape));
      compound->addChildShape(ToBt(X_BL_[l] * shape.X_LS), shapes_.back().get());
    }
  }
  auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody_.get(), body);
  collider->setCollisionShape(compound.get());
  shapes_.push_back(std::move(compound));
  colliders_.push_back(std::move(collider));
  return colliders_.back().get();
}

Eigen::VectorXd RobotMultibody::q() const {
  Eigen::VectorXd q(model_.num_positions());
  for (int k = 0; k < q.size(); ++k) q(k) = multibody_->getJointPos(k);
  return q;
}

Eigen::VectorXd RobotMultibody::qd() const {
  Eigen::VectorXd qd(model_.num_positions());
  for (int k = 0; k < qd.size(); ++k) qd(k) = multibody_->getJointVel(k);
  return qd;
}

void RobotMultibody::SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (int k = 0; k < q.size(); ++k) {
    multibody_->setJointPos(k, q(k));
    multibody_->setJointVel(k, qd(k));
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody_->forwardKinematics(world_to_local, local_origin);
  multibody_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void RobotMultibody::AddJointEfforts(const Eigen::VectorXd& tau) {
  for (int k = 0; k < tau.size(); ++k) multibody_->addJointTorque(k, tau(k));
}

Eigen::Isometry3d RobotMultibody::LinkPose(int link) const {
  const int b = body_of_link_[link];
  const btTransform X_WB = b < 0 ? multibody_->getBaseWorldTransform() : multibody_->getLink(b).m_cachedWorldTransform;
  return ToEigen(X_WB) * X_BL_[link];
}

std::optional<int> RobotMultibody::BodyOfCollider(const btCollisionObject* object) const {
  const auto* collider = btMultiBodyLinkCollider::upcast(object);
  if (!collider || collider->m_multiBody != multibody_.get()) return std::nullopt;
  return collider->m_link;
}

void RobotMultibody::SetFriction(double friction, double spinning_friction_m, double rolling_friction_m) {
  for (auto& collider : colliders_) {
    collider->setFriction(friction);
    collider->setSpinningFriction(spinning_friction_m);
    collider->setRollingFriction(rolling_friction_m);
  }
}

}  // namespace ringtoss
