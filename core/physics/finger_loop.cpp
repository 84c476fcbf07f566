#include "core/physics/finger_loop.h"

#include <algorithm>

namespace ringtoss {

double FingerLoopForce(const FingerLoop& loop, double q_ref, double q, double qd) {
  const double k = loop.stiffness_N_per_m, c = loop.damping_Ns_per_m, h = loop.time_step_s;
  if (!(loop.mass_kg > 0.0)) return k * (q_ref - q) - c * qd;  // a massless finger: nothing to integrate
  return (k * (q_ref - q) - (c + k * h) * qd) / (1.0 + (c * h + k * h * h) / loop.mass_kg);
}

double FingerMass_kg(const RobotModel& robot, int joint) {
  double mass_kg = 0.0;
  std::vector<int> links = {robot.joints()[joint].child_link};
  while (!links.empty()) {
    const Link& link = robot.links()[links.back()];
    links.pop_back();
    if (link.inertial) mass_kg += link.inertial->mass_kg;
    for (int j : link.child_joints) links.push_back(robot.joints()[j].child_link);
  }
  return mass_kg;
}

std::vector<double> FingerOpening(const FingerLoop& loop, double q0, double q_open, double open_speed_mps,
                                  double force_limit_N, int steps) {
  std::vector<double> q_out = {q0};
  double q = q0, qd = 0.0, q_ref = q0;
  for (int i = 0; i < steps; ++i) {
    // As JointController::Efforts: the reference moves first, then the force for the step.
    q_ref = std::min(q_open, q_ref + open_speed_mps * loop.time_step_s);
    const double force_N = std::clamp(FingerLoopForce(loop, q_ref, q, qd), -force_limit_N, force_limit_N);
    qd += loop.time_step_s * force_N / loop.mass_kg;
    q += loop.time_step_s * qd;
    q_out.push_back(q);
  }
  return q_out;
}

}  // namespace ringtoss
