#include "core/dynamics/inverse_dynamics.h"

// Spatial vectors are kept as pairs of 3-vectors in the body frame: motion [ω; v] with v the
// velocity of the frame origin, force [n; f] with n the moment about the origin (Featherstone's
// conventions, spatial accelerations). A body frame is its joint's child link frame, which is the
// joint frame after the motion (URDF), so the joint axis is the same vector in both.
// Body inertia (m, h = m·c, I_o about the origin) gives the momentum of [ω; v] as
// n = I_o ω + h × v, f = m v − h × ω.

#include <cmath>
#include <string>

#include "core/errors.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// x×ᵀ x× = (xᵀx) 1 − x xᵀ: the inertia of a unit point mass at x about the origin.
Matrix3d PointInertia(const Vector3d& x) { return x.squaredNorm() * Matrix3d::Identity() - x * x.transpose(); }

bool IsRevolute(JointType type) { return type == JointType::kRevolute || type == JointType::kContinuous; }

}  // namespace

InverseDynamics::InverseDynamics(const RobotModel& model) : model_(&model) {
  const std::vector<Link>& links = model.links();
  const std::vector<Joint>& joints = model.joints();
  // Body each link belongs to (-1: the base) and the link's pose in that body's frame.
  std::vector<int> link_body(links.size(), -1);
  std::vector<Isometry3d> X_BL(links.size(), Isometry3d::Identity());
  body_of_q_.assign(model.num_positions(), -1);
  // joints() is in tree order, so a joint's parent link is assigned before its child.
  for (const Joint& joint : joints) {
    const Isometry3d X_BJ = X_BL[joint.parent_link] * joint.X_PJ;
    if (joint.type == JointType::kFixed) {
      link_body[joint.child_link] = link_body[joint.parent_link];
      X_BL[joint.child_link] = X_BJ;
      continue;
    }
    Body body;
    body.parent = link_body[joint.parent_link];
    body.q_index = joint.q_index;
    body.type = joint.type;
    body.R_PJ = X_BJ.linear();
    body.p_PJ = X_BJ.translation();
    body.axis = joint.axis_J;
    body.axis_is_pos_z = joint.axis_J == Vector3d::UnitZ();
    body.axis_is_neg_z = joint.axis_J == -Vector3d::UnitZ();
    link_body[joint.child_link] = static_cast<int>(bodies_.size());
    body_of_q_[joint.q_index] = static_cast<int>(bodies_.size());
    bodies_.push_back(body);
  }
  for (std::size_t l = 0; l < links.size(); ++l) {
    if (link_body[l] < 0 || !links[l].inertial) continue;
    const Inertial& in = *links[l].inertial;
    BodyInertia& body = bodies_[link_body[l]].inertia;
    const Isometry3d X_BCm = X_BL[l] * in.X_LCm;
    const Vector3d& p_BCm = X_BCm.translation();
    const Matrix3d& R_BCm = X_BCm.linear();
    body.mass_kg += in.mass_kg;
    body.h_kgm += in.mass_kg * p_BCm;
    // Rotate I_Cm into body axes, then move it from Cm to the origin (parallel axes).
    body.I_Lo_kgm2 += R_BCm * in.I_Cm_kgm2 * R_BCm.transpose() + in.mass_kg * PointInertia(p_BCm);
  }

  const std::size_t n = bodies_.size();
  R_PC_.assign(n, Matrix3d::Identity());
  p_PC_.assign(n, Vector3d::Zero());
  w_.assign(n, Vector3d::Zero());
  v_.assign(n, Vector3d::Zero());
  dw_.assign(n, Vector3d::Zero());
  dv_.assign(n, Vector3d::Zero());
  n_.assign(n, Vector3d::Zero());
  f_.assign(n, Vector3d::Zero());
  tau_ = Eigen::VectorXd::Zero(model.num_positions());
}

void InverseDynamics::CheckVector(const Eigen::VectorXd& v, const char* what) const {
  if (v.size() != model_->num_positions()) {
    throw InputError("expected " + std::to_string(model_->num_positions()) + " joint " + what + ", got " +
                     std::to_string(v.size()));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw InputError("joint " + model_->joints()[model_->movable_joints()[i]].name + " " + what +
                       " must be finite");
    }
  }
}

void InverseDynamics::UpdateTransforms(const Eigen::VectorXd& q) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const double qb = q(body.q_index);
    Matrix3d& R_PC = R_PC_[b];
    p_PC_[b] = body.p_PJ;
    if (body.type == JointType::kPrismatic) {
      R_PC = body.R_PJ;
      p_PC_[b].noalias() += body.R_PJ * (qb * body.axis);
      continue;
    }
    const double s = std::sin(qb);
    const double c = std::cos(qb);
    if (body.axis_is_pos_z || body.axis_is_neg_z) {
      // Axis ±z (every iiwa joint): the rotation only mixes the first two columns of R_PJ.
      const double sz = body.axis_is_pos_z ? s : -s;
      R_PC.col(0) = c * body.R_PJ.col(0) + sz * body.R_PJ.col(1);
      R_PC.col(1) = c * body.R_PJ.col(1) - sz * body.R_PJ.col(0);
      R_PC.col(2) = body.R_PJ.col(2);
    } else {
      // Rodrigues: R_JC = c 1 + s [a]× + (1 − c) a aᵀ.
      const Vector3d& a = body.axis;
      Matrix3d a_cross;
      a_cross << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
      const Matrix3d R_JC = c * Matrix3d::Identity() + s * a_cross + (1.0 - c) * a * a.transpose();
      R_PC.noalias() = body.R_PJ * R_JC;
    }
  }
}

const Eigen::VectorXd& InverseDynamics::Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                const Eigen::VectorXd& qdd, const Vector3d& gravity_W,
                                                const Isometry3d& X_WB) {
  CheckVector(q, "positions");
  CheckVector(qd, "velocities");
  CheckVector(qdd, "accelerations");
  if (!gravity_W.allFinite()) throw InputError("gravity must be finite");
  if (!X_WB.matrix().allFinite()) throw InputError("base pose must be finite");

  UpdateTransforms(q);
  // A fixed base accelerating upward at −g is the same as gravity acting on every body.
  const Vector3d dv_base = -(X_WB.linear().transpose() * gravity_W);

  // Forward pass: velocities and accelerations; each body's net force goes into n_, f_.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const Matrix3d& R_PC = R_PC_[b];
    const Vector3d& p_PC = p_PC_[b];
    Vector3d& w = w_[b];
    Vector3d& v = v_[b];
    Vector3d& dw = dw_[b];
    Vector3d& dv = dv_[b];
    if (body.parent < 0) {
      w.setZero();
      v.setZero();
      dw.setZero();
      dv.noalias() = R_PC.transpose() * dv_base;
    } else {
      const int p = body.parent;
      w.noalias() = R_PC.transpose() * w_[p];
      v.noalias() = R_PC.transpose() * (v_[p] + w_[p].cross(p_PC));
      dw.noalias() = R_PC.transpose() * dw_[p];
      dv.noalias() = R_PC.transpose() * (dv_[p] + dw_[p].cross(p_PC));
    }
    const Vector3d s_qd = body.axis * qd(body.q_index);
    const Vector3d s_qdd = body.axis * qdd(body.q_index);
    if (IsRevolute(body.type)) {
      w += s_qd;
      dw += s_qdd + w.cross(s_qd);
      dv += v.cross(s_qd);
    } else {
      v += s_qd;
      dv += s_qdd + w.cross(s_qd);
    }
    const BodyInertia& in = bodies_[b].inertia;
    const Vector3d n_L = in.I_Lo_kgm2 * w + in.h_kgm.cross(v);  // momentum
    const Vector3d f_L = in.mass_kg * v - in.h_kgm.cross(w);
    n_[b].noalias() = in.I_Lo_kgm2 * dw + in.h_kgm.cross(dv) + w.cross(n_L) + v.cross(f_L);
    f_[b].noalias() = in.mass_kg * dv - in.h_kgm.cross(dw) + w.cross(f_L);
  }

  // Backward pass: project onto the joint axis, then hand the joint force to the parent.
  for (std::size_t b = bodies_.size(); b-- > 0;) {
    const Body& body = bodies_[b];
    tau_(body.q_index) = body.axis.dot(IsRevolute(body.type) ? n_[b] : f_[b]);
    if (body.parent < 0) continue;
    const Vector3d f_P = R_PC_[b] * f_[b];
    n_[body.parent] += R_PC_[b] * n_[b] + p_PC_[b].cross(f_P);
    f_[body.parent] += f_P;
  }
  return tau_;
}

Eigen::MatrixXd InverseDynamics::MassMatrix(const Eigen::VectorXd& q) {
  CheckVector(q, "positions");
  UpdateTransforms(q);
  const int nb = static_cast<int>(bodies_.size());

  // Composite inertias: each body plus everything outboard, in the body's frame.
  std::vector<BodyInertia> composite(nb);
  for (int b = 0; b < nb; ++b) composite[b] = bodies_[b].inertia;
  for (int b = nb - 1; b >= 0; --b) {
    const int p = bodies_[b].parent;
    if (p < 0) continue;
    const BodyInertia& c = composite[b];
    const Matrix3d& R = R_PC_[b];
    const Vector3d& x = p_PC_[b];
    const Vector3d Rh = R * c.h_kgm;
    BodyInertia& parent = composite[p];
    parent.mass_kg += c.mass_kg;
    parent.h_kgm += Rh + c.mass_kg * x;
    // Shift the origin by x: ∫|x + y|² 1 − (x + y)(x + y)ᵀ dm, with ∫y dm = R h.
    parent.I_Lo_kgm2 += R * c.I_Lo_kgm2 * R.transpose() + c.mass_kg * PointInertia(x) +
                        2.0 * x.dot(Rh) * Matrix3d::Identity() - x * Rh.transpose() - Rh * x.transpose();
  }

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(model_->num_positions(), model_->num_positions());
  for (int b = 0; b < nb; ++b) {
    const Body& body = bodies_[b];
    const bool revolute = IsRevolute(body.type);
    const Vector3d w = revolute ? body.axis : Vector3d::Zero();
    const Vector3d v = revolute ? Vector3d::Zero() : body.axis;
    // Force needed to accelerate the composite body b along its joint at unit rate.
    const BodyInertia& c = composite[b];
    Vector3d n = c.I_Lo_kgm2 * w + c.h_kgm.cross(v);
    Vector3d f = c.mass_kg * v - c.h_kgm.cross(w);
    M(body.q_index, body.q_index) = body.axis.dot(revolute ? n : f);
    for (int j = b; bodies_[j].parent >= 0;) {
      const Vector3d f_P = R_PC_[j] * f;
      n = R_PC_[j] * n + p_PC_[j].cross(f_P);
      f = f_P;
      j = bodies_[j].parent;
      const Body& ancestor = bodies_[j];
      const double m = ancestor.axis.dot(IsRevolute(ancestor.type) ? n : f);
      M(body.q_index, ancestor.q_index) = m;
      M(ancestor.q_index, body.q_index) = m;
    }
  }
  return M;
}

Eigen::VectorXd InverseDynamics::GravityTorques(const Eigen::VectorXd& q, const Vector3d& gravity_W,
                                                const Isometry3d& X_WB) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_->num_positions());
  return Compute(q, zero, zero, gravity_W, X_WB);
}

}  // namespace ringtoss
