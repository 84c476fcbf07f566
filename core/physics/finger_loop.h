#pragma once
// One finger's position loop, as the joint controller runs it each step, and the finger's opening
// that it gives: the one model of how fast a released finger really leaves the ring, shared by
// the controller (the world's fingers) and the planner (its follow-through clearance).
//
// The loop is a spring and damper on the finger's reference. Bullet steps the finger by
// semi-implicit Euler, so an explicit force k e − c q̇ diverges once c h / m > 2: the Panda's
// 15 g finger (40 N·s/m at 1 ms: 2.7) and the UR5e gripper's 20 g one (2.0) chattered at the force
// limit after every release. The force is therefore taken implicit in the step's new position and
// rate (the "stable PD" form): stable for any mass and step, and the same continuous loop. The
// controller takes it for an opening finger, which nothing blocks (a squeezing one keeps the
// explicit spring, whose force the blocked finger must exert in full).

#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

struct FingerLoop {
  double stiffness_N_per_m = 2000.0;
  double damping_Ns_per_m = 40.0;
  double mass_kg = 0.05;  // what the finger joint moves (FingerMass_kg)
  double time_step_s = 0.001;
};

// The loop's force for one step from (q, q̇) towards q_ref, before the force limit: the force F
// with F = k (q_ref − q') − c q̇', where q̇' = q̇ + h F / m and q' = q + h q̇'.
double FingerLoopForce(const FingerLoop& loop, double q_ref, double q, double qd);

// The mass a prismatic joint moves along its axis: its child link's and everything it carries.
double FingerMass_kg(const RobotModel& robot, int joint);

// The finger's position at each step after an open command given at step 0, the finger at rest
// at q0 (on the tube): the reference starts there (the controller's let-go) and moves at
// open_speed_mps up to q_open; the force saturates at force_limit_N. Entry i is q after i steps
// (entry 0 is q0). Nothing touches the finger and its weight is compensated, as the computed
// torque does: an upper bound on how far the real finger has opened.
std::vector<double> FingerOpening(const FingerLoop& loop, double q0, double q_open, double open_speed_mps,
                                  double force_limit_N, int steps);

}  // namespace ringtoss
