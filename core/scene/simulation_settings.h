#pragma once
// The settings the planner and the simulator must agree on, as one value: the scene carries it
// (Scene::simulation), the planner plans with it and the physics world steps with it, so a plan's
// release sits on the world's step grid and its finger timing is the world's.

namespace ringtoss {

struct SimulationSettings {
  double time_step_s = 0.001;
  // The fingers' reference moves towards a closing command at this speed (a gentle grasp: the
  // WSG 50 can go 0.42 m/s, but slamming 80 g of finger into a 1 g ring throws it out).
  double gripper_speed_mps = 0.05;
  // An opening finger lets go at once (its reference starts from where the finger is, not from
  // where a squeeze had wound it up) and opens at this speed: the WSG 50's top speed.
  double gripper_open_speed_mps = 0.42;
};

// Throws InputError for a time step outside [kMinTimeStep_s, kMaxTimeStep_s] (scene.h) or a
// gripper speed that is not > 0.
void CheckSimulationSettings(const SimulationSettings& settings);

}  // namespace ringtoss
