#include "core/collision/collision_model.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/bullet_convert.h"
#include "core/physics/ring_shape.h"
#include "core/scene/robot_roles.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// Boxes and cylinders keep their full extents in Bullet; the margin only rounds their edges, by
// this much (0.1 mm: GJK is robust with a margin, and the rounding is far below any clearance).
constexpr double kShapeMargin_m = 1e-4;
// Two links touch at q = 0 when they are this close (the URDF's primitives often overlap there).
constexpr double kTouchingAtZero_m = 0.0;

struct PlacedShape {
  const btConvexShape* shape = nullptr;
  btTransform X_BS;
};

}  // namespace

struct CollisionModel::Shapes {
  std::vector<std::unique_ptr<btConvexShape>> owned;
  std::vector<RingCollisionShape> rings;
  std::vector<std::vector<PlacedShape>> of_body;
};

namespace {

std::unique_ptr<btConvexShape> MakeShape(const CollisionShape& s, const std::string& where) {
  auto positive = [&](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InputError(where + ": collision " + ShapeTypeName(s.type) + " " + what + " must be > 0 m, got " +
                       ShortestText(v));
    }
  };
  std::unique_ptr<btConvexShape> out;
  switch (s.type) {
    case ShapeType::kBox:
      for (int i = 0; i < 3; ++i) positive(s.box_size_m(i), "size");
      out = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * s.box_size_m)));
      out->setMargin(kShapeMargin_m);
      break;
    case ShapeType::kCylinder:
      positive(s.radius_m, "radius");
      positive(s.length_m, "length");
      out = std::make_unique<btCylinderShapeZ>(btVector3(s.radius_m, s.radius_m, 0.5 * s.length_m));
      out->setMargin(kShapeMargin_m);
      break;
    case ShapeType::kSphere:
      positive(s.radius_m, "radius");
      out = std::make_unique<btSphereShape>(s.radius_m);
      break;
    case ShapeType::kCapsule:
      positive(s.radius_m, "radius");
      out = std::make_unique<btCapsuleShapeZ>(s.radius_m, std::max(0.0, s.length_m));
      break;
  }
  return out;
}

// The bounding sphere of placed shapes: the centre of their AABBs' union, the farthest AABB corner.
void BoundShapes(const std::vector<PlacedShape>& shapes, CollisionBody& body) {
  if (shapes.empty()) return;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes;
  for (const PlacedShape& p : shapes) {
    btVector3 a, b;
    p.shape->getAabb(p.X_BS, a, b);
    boxes.push_back({ToEigen(a), ToEigen(b)});
    lo = lo.cwiseMin(ToEigen(a));
    hi = hi.cwiseMax(ToEigen(b));
  }
  body.bound_centre_B = 0.5 * (lo + hi);
  double r = 0.0;
  for (const auto& [a, b] : boxes) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner(i & 1 ? b.x() : a.x(), i & 2 ? b.y() : a.y(), i & 4 ? b.z() : a.z());
      r = std::max(r, (corner - body.bound_centre_B).norm());
    }
  }
  body.bound_radius_m = r;
}

BodyDistance ShapeDistance(const PlacedShape& a, const btTransform& X_WA, const PlacedShape& b, const btTransform& X_WB) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector detector(a.shape, b.shape, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = X_WA * a.X_BS;
  input.m_transformB = X_WB * b.X_BS;
  input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
  btPointCollector result;
  detector.getClosestPoints(input, result, nullptr);
  BodyDistance d;
  if (!result.m_hasResult) {
    // GJK gives up only on degenerate input; the shapes' centres bound the distance from above.
    d.distance_m = (input.m_transformA.getOrigin() - input.m_transformB.getOrigin()).length();
    d.p_A_W = ToEigen(input.m_transformA.getOrigin());
    d.p_B_W = ToEigen(input.m_transformB.getOrigin());
    return d;
  }
  d.distance_m = result.m_distance;
  d.p_B_W = ToEigen(result.m_pointInWorld);
  d.p_A_W = d.p_B_W + result.m_distance * ToEigen(result.m_normalOnBInWorld);
  return d;
}

// Distance of a placed shape to the half-space below height h along up: its lowest support point.
BodyDistance GroundDistance(const PlacedShape& s, const btTransform& X_WB, const Eigen::Vector3d& up_W, double h_m) {
  const btTransform X_WS = X_WB * s.X_BS;
  const btVector3 down_S = X_WS.getBasis().transpose() * ToBt(Eigen::Vector3d(-up_W));
  const Eigen::Vector3d p_W = ToEigen(X_WS * s.shape->localGetSupportingVertex(down_S));
  BodyDistance d;
  d.distance_m = p_W.dot(up_W) - h_m;
  d.p_A_W = p_W;
  d.p_B_W = p_W - d.distance_m * up_W;
  return d;
}

}  // namespace

CollisionModel::CollisionModel(const Scene& scene, const RobotModel& robot) : shapes_(std::make_unique<Shapes>()) {
  Shapes& sh = *shapes_;
  auto add_body = [&](CollisionBody body, std::vector<PlacedShape> shapes, const Eigen::Isometry3d& X_WB) {
    BoundShapes(shapes, body);
    bodies_.push_back(std::move(body));
    sh.of_body.push_back(std::move(shapes));
    scene_poses_.push_back(X_WB);
    return static_cast<int>(bodies_.size()) - 1;
  };
  auto own = [&](std::unique_ptr<btConvexShape> shape) {
    sh.owned.push_back(std::move(shape));
    return sh.owned.back().get();
  };
  auto ring_shapes = [&](const RingSpec& ring) {
    sh.rings.push_back(BuildRingCollisionShape(ring, RingShapeOptions{}));
    const btCompoundShape& compound = *sh.rings.back().compound;
    std::vector<PlacedShape> out;
    for (int i = 0; i < compound.getNumChildShapes(); ++i) {
      out.push_back({static_cast<const btConvexShape*>(compound.getChildShape(i)), compound.getChildTransform(i)});
    }
    return out;
  };

  // Robot links: world-fixed when no movable joint lies between them and the root.
  rigid_group_of_link_.clear();
  const auto& links = robot.links();
  body_of_link_.assign(links.size(), std::nullopt);
  std::vector<bool> fixed_to_world(links.size(), false);
  std::vector<int> rigid_group(links.size(), -1);  // links joined by fixed joints share a group
  for (size_t l = 0; l < links.size(); ++l) {
    const int pj = links[l].parent_joint;
    if (pj < 0) {
      fixed_to_world[l] = true;
      rigid_group[l] = static_cast<int>(l);
    } else {
      const Joint& j = robot.joints()[pj];
      fixed_to_world[l] = j.type == JointType::kFixed && fixed_to_world[j.parent_link];
      rigid_group[l] = j.type == JointType::kFixed ? rigid_group[j.parent_link] : static_cast<int>(l);
    }
  }
  rigid_group_of_link_ = rigid_group;
  // The fingers' links, from the robot's roles; a robot with no gripper has none.
  std::vector<bool> finger_link(links.size(), false);
  std::optional<ResolvedRoles> roles;
  try {
    roles = ResolveRobotRoles(robot, scene.robot.roles);
  } catch (const RoleError&) {
  }
  for (size_t l = 0; roles && l < links.size(); ++l) {
    for (int at = static_cast<int>(l); at >= 0 && links[at].parent_joint >= 0; at = robot.joints()[links[at].parent_joint].parent_link) {
      for (const FingerRole& f : roles->fingers) finger_link[l] = finger_link[l] || links[at].parent_joint == f.joint;
    }
  }
  for (size_t l = 0; l < links.size(); ++l) {
    if (links[l].collisions.empty()) continue;
    std::vector<PlacedShape> placed;
    for (const CollisionShape& s : links[l].collisions) {
      placed.push_back({own(MakeShape(s, robot.name() + " link '" + links[l].name + "'")), ToBt(s.X_LS)});
    }
    CollisionBody body;
    body.name = links[l].name;
    body.role = CollisionRole::kRobotLink;
    body.link = static_cast<int>(l);
    body.world_fixed = fixed_to_world[l];
    body.rigid_group = rigid_group[l];
    body.finger = finger_link[l];
    body_of_link_[l] = add_body(body, std::move(placed), Eigen::Isometry3d::Identity());
    robot_.push_back(*body_of_link_[l]);
  }

  // The thrown object, then the static scene.
  {
    CollisionBody body;
    body.role = CollisionRole::kThrown;
    body.name = ThrownObjectName(scene.game);
    if (scene.game == Game::kPegIntoRing) {
      CollisionShape cyl;
      cyl.type = ShapeType::kCylinder;
      cyl.radius_m = scene.peg.radius_m;
      cyl.length_m = scene.peg.length_m;
      thrown_ = add_body(body, {{own(MakeShape(cyl, "peg")), btTransform::getIdentity()}}, scene.peg.X_WCylinder);
    } else {
      thrown_ = add_body(body, ring_shapes(scene.ring), scene.ring.X_WRing);
    }
  }
  {
    CollisionShape box;
    box.type = ShapeType::kBox;
    box.box_size_m = scene.platform.size_m;
    CollisionBody body;
    body.name = "platform";
    body.world_fixed = true;
    static_.push_back(add_body(body, {{own(MakeShape(box, "platform")), btTransform::getIdentity()}},
                               scene.platform.X_WBox));
  }
  {
    CollisionBody body;
    body.name = TargetObjectName(scene.game);
    body.world_fixed = true;
    if (scene.game == Game::kPegIntoRing) {
      static_.push_back(add_body(body, ring_shapes(scene.ring), scene.ring.X_WRing));
    } else {
      CollisionShape cyl;
      cyl.type = ShapeType::kCylinder;
      cyl.radius_m = scene.peg.radius_m;
      cyl.length_m = scene.peg.length_m;
      static_.push_back(add_body(body, {{own(MakeShape(cyl, "peg")), btTransform::getIdentity()}}, scene.peg.X_WCylinder));
    }
  }
  if (scene.ground.enabled) {
    CollisionBody body;
    body.name = "ground";
    body.role = CollisionRole::kGround;
    body.world_fixed = true;
    ground_height_m_ = scene.ground.height_m;
    bodies_.push_back(body);
    sh.of_body.push_back({});
    scene_poses_.push_back(Eigen::Isometry3d::Identity());
    ground_ = static_cast<int>(bodies_.size()) - 1;
    static_.push_back(ground_);
  }
  // The scene's objects are obstacles where they start (a free one too: the planner does not
  // foresee it moving).
  for (const ObjectSpec& object : scene.objects) {
    CollisionBody body;
    body.name = object.name;
    body.world_fixed = true;
    static_.push_back(add_body(body, {{own(MakeShape(object.shape, "object " + object.name)), btTransform::getIdentity()}},
                               object.X_WObject));
  }

  // Allowed pairs.
  const int n = static_cast<int>(bodies_.size());
  allowed_matrix_.assign(n, std::vector<bool>(n, false));
  auto allow = [&](int a, int b, const std::string& why) {
    if (a > b) std::swap(a, b);
    if (allowed_matrix_[a][b]) return;
    allowed_matrix_[a][b] = allowed_matrix_[b][a] = true;
    allowed_.push_back({a, b, why});
  };
  const std::vector<Eigen::Isometry3d> X_WL0 =
      ComputeLinkPoses(robot, Eigen::VectorXd::Zero(robot.num_positions()), scene.robot.X_WBase);
  for (size_t i = 0; i < robot_.size(); ++i) {
    for (size_t j = i + 1; j < robot_.size(); ++j) {
      const CollisionBody& A = bodies_[robot_[i]];
      const CollisionBody& B = bodies_[robot_[j]];
      const int ga = rigid_group[A.link], gb = rigid_group[B.link];
      auto parent_group = [&](int group) {
        const int pj = links[group].parent_joint;
        return pj < 0 ? -1 : rigid_group[robot.joints()[pj].parent_link];
      };
      if (ga == gb) {
        allow(robot_[i], robot_[j], "rigidly attached");
      } else if (parent_group(ga) == gb || parent_group(gb) == ga) {
        allow(robot_[i], robot_[j], "adjacent");
      } else if (Distance(robot_[i], X_WL0[A.link], robot_[j], X_WL0[B.link]).distance_m <= kTouchingAtZero_m) {
        allow(robot_[i], robot_[j], "touching at q = 0");
      }
    }
  }
  for (const auto& [a, b] : scene.robot.allowed_collisions) {
    const std::optional<int> la = robot.FindLink(a), lb = robot.FindLink(b);
    if (!la || !lb || !body_of_link_[*la] || !body_of_link_[*lb]) {
      throw InputError("robot.allowed_collisions: no collision body for link '" + (la && body_of_link_[*la] ? b : a) + "'");
    }
    allow(*body_of_link_[*la], *body_of_link_[*lb], "scene robot.allowed_collisions");
  }
  if (ground_ >= 0) {
    for (int b : robot_) {
      if (bodies_[b].world_fixed) allow(b, ground_, "base on the ground");
    }
  }
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

std::optional<int> CollisionModel::BodyOfLink(int link) const {
  if (link < 0 || link >= static_cast<int>(body_of_link_.size())) return std::nullopt;
  return body_of_link_[link];
}

const Eigen::Isometry3d& CollisionModel::scene_pose(int body) const { return scene_poses_.at(body); }

Eigen::Isometry3d CollisionModel::BodyPose(int body, const std::vector<Eigen::Isometry3d>& X_WL,
                                           const std::optional<Eigen::Isometry3d>& X_WThrown) const {
  if (body == thrown_ && X_WThrown) return *X_WThrown;
  if (bodies_[body].role == CollisionRole::kRobotLink) return X_WL[bodies_[body].link];
  return scene_poses_[body];
}

int CollisionModel::RigidGroupOfLink(int link) const {
  return link >= 0 && link < static_cast<int>(rigid_group_of_link_.size()) ? rigid_group_of_link_[link] : -1;
}

bool CollisionModel::IsAllowed(int a, int b) const { return allowed_matrix_[a][b]; }

BodyDistance CollisionModel::Distance(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB) const {
  const auto& of_body = shapes_->of_body;
  BodyDistance best;
  best.distance_m = std::numeric_limits<double>::infinity();
  if (a == ground_ || b == ground_) {
    const bool a_ground = a == ground_;
    const int other = a_ground ? b : a;
    const btTransform X = ToBt(a_ground ? X_WB : X_WA);
    for (const PlacedShape& s : of_body[other]) {
      BodyDistance d = GroundDistance(s, X, up_W_, ground_height_m_);
      if (d.distance_m < best.distance_m) {
        if (a_ground) std::swap(d.p_A_W, d.p_B_W);
        best = d;
      }
    }
    return best;
  }
  const btTransform Xa = ToBt(X_WA), Xb = ToBt(X_WB);
  for (const PlacedShape& sa : of_body[a]) {
    for (const PlacedShape& sb : of_body[b]) {
      const BodyDistance d = ShapeDistance(sa, Xa, sb, Xb);
      if (d.distance_m < best.distance_m) best = d;
    }
  }
  return best;
}

}  // namespace ringtoss
