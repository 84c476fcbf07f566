#pragma once
// What the physics world asks for the robot's joint efforts each step. The world applies them
// (after its own limits) and steps; it knows no controller beyond this. JointController is the
// one the world builds; a test or an experiment may put another in (PhysicsWorld::SetController).

#include <Eigen/Core>

namespace ringtoss {

class RobotController {
 public:
  virtual ~RobotController() = default;
  // The efforts (one per q index, N·m or N) for the step from time_s with the robot at (q, qd);
  // valid until the next call.
  virtual const Eigen::VectorXd& Efforts(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double time_s,
                                         double h) = 0;
  // The robot was teleported to q at rest.
  virtual void Reset(const Eigen::VectorXd& q) = 0;
};

}  // namespace ringtoss
