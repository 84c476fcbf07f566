#pragma once
// Torque-free rotation of a rigid body over one time step, conserving its angular momentum.
//
// Why: Bullet's default gyroscopic term (BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY) is one implicit
// Euler step, which damps a tumbling body at about Ω²h/2 per second: a ring tumbling at 7 rad/s
// lost 4-6 % of its rotational energy in 2 s and its angular momentum drifted 1.6 %.
//
// The step splits the kinetic energy H = ½ Σ L_i² / I_i (body frame) into three parts whose flows
// are exact rotations: |L|² / 2I_a (a turn about the world's L), and L_c²/2·(1/I_c − 1/I_a) and
// L_b²/2·(1/I_b − 1/I_a) (turns about body axes c and b), composed symmetrically (Strang). Every
// part keeps L_W, so the angular momentum is exact to round-off; the method is symplectic and
// second order, so the energy error is O(h²) and bounded. a and b are the two closest principal
// moments: for a symmetric top (I_a = I_b, the round ring) the b part vanishes, the other two
// commute, and the step is the exact solution.

#include <Eigen/Core>

namespace ringtoss {

// The body's orientation after h seconds of free rotation from R_WB with angular momentum L_W
// (world frame, kg·m²/s) and principal moments I_B (kg·m², along B's axes, each > 0).
Eigen::Matrix3d RotateFreely(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& L_W, const Eigen::Vector3d& I_B,
                             double h_s);

}  // namespace ringtoss
