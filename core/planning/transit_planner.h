#pragma once
// Collision-free joint-space moves between two rests (the transit segments of a toss: to the
// pregrasp, to the throw's start), with OMPL's RRTConnect (the motion-planning library MoveIt
// uses) in the arm's joint space. A state is valid when every checked pair keeps the clearance
// (ConfigurationClearance); a motion between two states is checked by conservative advancement
// along the straight joint-space line, so it cannot pass through an obstacle between samples.
// The path is then shortened by a deterministic shortcut pass (every shortcut checked the same
// way). Straight joint-space lines are what rest-to-rest quintics follow, so the timed path is the
// checked one.
//
// Deterministic: the sampler draws from its own seeded generator and the search stops after a
// fixed number of states, not a wall-clock budget (the time limit is only a backstop).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/robot_model.h"

namespace ringtoss {

struct TransitQuery {
  const CollisionModel* model = nullptr;
  const RobotModel* robot = nullptr;
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();
  std::vector<int> arm_q_indices;  // the joints planned over
  Eigen::VectorXd q_from;          // every q entry (the others stay as here)
  Eigen::VectorXd q_to;            // every q entry; only the arm's are used
  // The thrown object: held in hand_link at X_LH (the fingers may touch it), or at its scene pose.
  bool holding = false;
  int hand_link = -1;
  Eigen::Isometry3d X_LH = Eigen::Isometry3d::Identity();
  double min_clearance_m = 0.01;
};

struct TransitOptions {
  std::uint64_t seed = 1;
  long long max_states = 20000;  // validity checks before giving up
  double time_limit_s = 5.0;     // backstop
  double limit_margin_rad = 0.02;  // stay this far inside the position limits
};

struct TransitResult {
  bool direct = false;  // the straight move was clear; no search was needed
  std::vector<Eigen::VectorXd> waypoints_arm;  // arm positions from q_from's to q_to's, both included
  long long state_checks = 0;
  double duration_s = 0.0;  // planning time
};

// Is the straight joint-space move from a to b (every q entry) clear?
bool TransitMoveClear(const TransitQuery& query, const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b);

// nullopt when no path was found within the options' budget.
std::optional<TransitResult> PlanTransit(const TransitQuery& query, const TransitOptions& options = {});

}  // namespace ringtoss
