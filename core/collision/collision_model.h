#pragma once
// The planner's collision model of the robot and the scene: every robot link's URDF collision
// primitives, the thrown object (the ring's capsules or hulls, or the peg's cylinder; carried by
// the hand while held), the static scene (platform, the target: peg or ring, the ground and the
// scene's objects, at their start poses), and
// the signed distance between two bodies from Bullet's GJK/EPA (btGjkPairDetector) — the same
// shapes the physics world collides, queried without a simulation. The ground is a half-space:
// a body's distance to it is its support point against the ground's normal.
//
// Self pairs: adjacent links (a joint between them, fixed joints merged) and pairs that touch at
// q = 0 (in the URDF's zero pose) are allowed; a link that no joint moves (fixed to the world)
// against the ground is allowed (the base stands on it). AllowedPairs() lists them with why.
// Units: m; poses in the world frame W.

#include <BulletCollision/CollisionShapes/btConvexShape.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace ringtoss {

enum class CollisionRole {
  kRobotLink,  // moves with the robot's joints
  kThrown,     // the thrown object: at its scene pose until grasped, then with the hand
  kStatic,     // platform, target (peg, or the ring in peg_into_ring), the scene's objects
  kGround,     // the half-space below the ground plane
};

struct CollisionBody {
  std::string name;  // the link's name, or "ring", "peg", "platform", "ground", an object's name
  CollisionRole role = CollisionRole::kStatic;
  int link = -1;     // robot link index (kRobotLink)
  // Fixed to the world: a static object, or a robot link no joint moves.
  bool world_fixed = false;
  // Robot links joined by fixed joints share a rigid group (the link nearest the root); -1 else.
  int rigid_group = -1;
  // A robot link a finger role's joint moves (robot_roles.h): the finger and what it carries.
  bool finger = false;
  // A sphere holding every shape, in the body frame: a cheap lower bound on distances.
  Eigen::Vector3d bound_centre_B = Eigen::Vector3d::Zero();
  double bound_radius_m = 0.0;
};

// The signed distance between two bodies: > 0 apart, < 0 penetrating; p_A_W, p_B_W the witness
// points on each.
struct BodyDistance {
  double distance_m = 0.0;
  Eigen::Vector3d p_A_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_B_W = Eigen::Vector3d::Zero();
};

struct AllowedPair {
  int a = -1, b = -1;  // body indices, a < b
  std::string why;     // "adjacent", "touching at q = 0", "base on the ground"
};

class CollisionModel {
 public:
  // Throws InputError for a shape Bullet cannot represent (a non-positive size).
  CollisionModel(const Scene& scene, const RobotModel& robot);
  ~CollisionModel();
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;

  const std::vector<CollisionBody>& bodies() const { return bodies_; }
  // Body index of a robot link with collision shapes; nullopt for a link without any.
  std::optional<int> BodyOfLink(int link) const;
  int thrown_body() const { return thrown_; }
  int ground_body() const { return ground_; }  // -1 without a ground
  double ground_height_m() const { return ground_height_m_; }
  // The static scene bodies (platform, target, ground, the scene's objects), in that order.
  const std::vector<int>& static_bodies() const { return static_; }
  // The robot's bodies, in link order.
  const std::vector<int>& robot_bodies() const { return robot_; }

  // Pose of a static body (the thrown object's at the scene's start).
  const Eigen::Isometry3d& scene_pose(int body) const;
  // Pose of any body: a robot link's from the link poses X_WL (ComputeLinkPoses), the thrown
  // object at X_WThrown (nullopt: its scene pose), the static scene where it stands.
  Eigen::Isometry3d BodyPose(int body, const std::vector<Eigen::Isometry3d>& X_WL,
                             const std::optional<Eigen::Isometry3d>& X_WThrown = std::nullopt) const;

  // Signed distance between bodies a and b posed at X_WA and X_WB (the ground's pose is ignored).
  BodyDistance Distance(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB) const;

  // Self pairs and robot–ground pairs never checked, with the reason.
  const std::vector<AllowedPair>& allowed_pairs() const { return allowed_; }
  bool IsAllowed(int a, int b) const;
  // The rigid group of a robot link (links joined by fixed joints share one); -1 for a bad index.
  int RigidGroupOfLink(int link) const;

  struct Shapes;  // the Bullet shapes of each body (collision_model.cpp)

 private:
  std::vector<CollisionBody> bodies_;
  std::vector<std::optional<int>> body_of_link_;
  std::vector<int> robot_, static_;
  int thrown_ = -1;
  int ground_ = -1;
  Eigen::Vector3d up_W_ = Eigen::Vector3d::UnitZ();
  double ground_height_m_ = 0.0;
  std::vector<Eigen::Isometry3d> scene_poses_;
  std::vector<AllowedPair> allowed_;
  std::vector<std::vector<bool>> allowed_matrix_;
  std::vector<int> rigid_group_of_link_;
  std::unique_ptr<Shapes> shapes_;
};

}  // namespace ringtoss
