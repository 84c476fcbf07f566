#include "core/dynamics/multibody_dynamics.h"

// Spatial vectors are pairs of 3-vectors in the body frame (Featherstone's conventions, spatial
// accelerations): motion [ω; v] with v the velocity of the frame origin, force [n; f] with n the
// moment about the origin. Body inertia (m, h = m·c, I_o about the origin) gives the momentum of
// [ω; v] as n = I_o ω + h × v, f = m v − h × ω.

#include "core/kinematics/multibody_kinematics.h"

namespace ringtoss {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// x×ᵀ x× = (xᵀx) 1 − x xᵀ: the inertia of a unit point mass at x about the origin.
Matrix3d PointInertia(const Vector3d& x) { return x.squaredNorm() * Matrix3d::Identity() - x * x.transpose(); }

bool IsRevolute(const BodyJoint& joint) { return joint.type() == BodyJointType::kRevolute; }

// The joint's share of a spatial force [n; f] in its body's frame.
double ProjectOnJoint(const BodyJoint& joint, const Vector3d& n, const Vector3d& f) {
  return joint.axis_J().dot(IsRevolute(joint) ? n : f);
}

// Hands a spatial force [n; f] in body frame C to its parent's frame: f_P = R f, n_P = R n + p × f_P.
[[gnu::always_inline]] inline void ForceToParent(const Matrix3d& R_PC, const Vector3d& p_PC, Vector3d& n, Vector3d& f) {
  f = R_PC * f;
  n = R_PC * n + p_PC.cross(f);
}

}  // namespace

void RecursiveNewtonEuler(const MultibodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd, const Vector3d& dv_base_B, MultibodyData& data,
                          Eigen::Ref<Eigen::VectorXd> tau) {
  UpdateJointTransforms(model, q, Followers::kOwnEntry, model.all_bodies(), data);
  data.FitForces(model);
  // Each body's net force: the rate of its momentum.
  UpdateMotions(model, qd, qdd, Followers::kOwnEntry, dv_base_B, data, [&](BodyIndex b, const BodyMotion& m) {
    const BodyInertia& in = model.body(b).inertia;
    const Vector3d n_L = in.I_Lo_kgm2 * m.w + in.h_kgm.cross(m.v);  // momentum
    const Vector3d f_L = in.mass_kg * m.v - in.h_kgm.cross(m.w);
    // Term by term (the same sums in the same order): as one expression GCC 12 built the cross
    // products in stack slots that the next load could not take from the store (measured: RNEA
    // 17 % slower).
    BodyForce& force = data.force[b.value];
    force.n = in.I_Lo_kgm2 * m.dw;
    force.n += in.h_kgm.cross(m.dv);
    force.n += m.w.cross(n_L);
    force.n += m.v.cross(f_L);
    force.f = in.mass_kg * m.dv;
    force.f -= in.h_kgm.cross(m.dw);
    force.f += m.w.cross(f_L);
  });
  // Backward pass: project onto the joint axis, then hand the joint force to the parent.
  for (int b = model.num_bodies(); b-- > 0;) {
    const MultibodyBody& body = model.bodies()[b];
    tau(body.q.value) = ProjectOnJoint(body.joint, data.force[b].n, data.force[b].f);
    if (!body.parent.valid()) continue;
    Vector3d n = data.force[b].n, f = data.force[b].f;
    ForceToParent(data.R_PC[b], data.p_PC[b], n, f);
    data.force[body.parent.value].n += n;
    data.force[body.parent.value].f += f;
  }
}

void CompositeRigidBodyMassMatrix(const MultibodyModel& model, MultibodyData& data, Eigen::Ref<Eigen::MatrixXd> M) {
  data.FitComposites(model);
  const int nb = model.num_bodies();
  const std::vector<MultibodyBody>& bodies = model.bodies();
  // Composite inertias: each body plus everything outboard, in the body's frame.
  for (int b = 0; b < nb; ++b) data.composite[b] = bodies[b].inertia;
  for (int b = nb - 1; b >= 0; --b) {
    if (!bodies[b].parent.valid()) continue;
    const BodyInertia& c = data.composite[b];
    const Matrix3d& R = data.R_PC[b];
    const Vector3d& x = data.p_PC[b];
    const Vector3d Rh = R * c.h_kgm;
    BodyInertia& parent = data.composite[bodies[b].parent.value];
    parent.mass_kg += c.mass_kg;
    parent.h_kgm += Rh + c.mass_kg * x;
    // Shift the origin by x: ∫|x + y|² 1 − (x + y)(x + y)ᵀ dm, with ∫y dm = R h.
    parent.I_Lo_kgm2 += R * c.I_Lo_kgm2 * R.transpose() + c.mass_kg * PointInertia(x) +
                        2.0 * x.dot(Rh) * Matrix3d::Identity() - x * Rh.transpose() - Rh * x.transpose();
  }

  M.setZero();
  for (int b = 0; b < nb; ++b) {
    const MultibodyBody& body = bodies[b];
    const bool revolute = IsRevolute(body.joint);
    const Vector3d& axis = body.joint.axis_J();
    const Vector3d w = revolute ? axis : Vector3d::Zero();
    const Vector3d v = revolute ? Vector3d::Zero() : axis;
    // Force needed to accelerate the composite body b along its joint at unit rate, then carried
    // down to each ancestor's joint.
    const BodyInertia& c = data.composite[b];
    Vector3d n = c.I_Lo_kgm2 * w + c.h_kgm.cross(v);
    Vector3d f = c.mass_kg * v - c.h_kgm.cross(w);
    M(body.q.value, body.q.value) = ProjectOnJoint(body.joint, n, f);
    for (int j = b; bodies[j].parent.valid();) {
      ForceToParent(data.R_PC[j], data.p_PC[j], n, f);
      j = bodies[j].parent.value;
      const double m = ProjectOnJoint(bodies[j].joint, n, f);
      M(body.q.value, bodies[j].q.value) = m;
      M(bodies[j].q.value, body.q.value) = m;
    }
  }
}

}  // namespace ringtoss
