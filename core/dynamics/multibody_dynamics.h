#pragma once
// The dynamic walks over a MultibodyModel, in a MultibodyData: recursive Newton–Euler (RNEA) for
// τ = M(q) q̈ + C(q, q̇) q̇ + g(q), and the composite-rigid-body algorithm (CRBA) for M(q). Every
// body moves by its own entry of q (Followers::kOwnEntry: physics drives a follower as a joint
// of its own). No input checks here (InverseDynamics checks): sizes must match the model.
// Units: m, rad, kg, s; τ in N·m (revolute) or N (prismatic), indexed like q.

#include <Eigen/Core>

#include "core/model/multibody_data.h"
#include "core/model/multibody_model.h"

namespace ringtoss {

// τ for accelerations qdd at (q, qd), the base at rest with its frame accelerating at dv_base_B
// (spatial, in the base frame: −R_WBᵀ g puts gravity g on every body). Into tau (num_positions
// entries); leaves the joint transforms at q in data.R_PC, p_PC.
void RecursiveNewtonEuler(const MultibodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd, const Eigen::Vector3d& dv_base_B, MultibodyData& data,
                          Eigen::Ref<Eigen::VectorXd> tau);

// M at the joint transforms data.R_PC, p_PC (UpdateJointTransforms at q first), into M
// (num_positions square; every entry written).
void CompositeRigidBodyMassMatrix(const MultibodyModel& model, MultibodyData& data, Eigen::Ref<Eigen::MatrixXd> M);

}  // namespace ringtoss
