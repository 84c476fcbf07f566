// The planner's distance queries, Bullet against FCL, and the clearance check of whole plans.
//
// 1. Peers (interleaved, median of per-round ratios, as the machine's speed drifts): the signed
//    distance of every pair the plan check looks at (robot links against the platform, the peg and
//    each other; the ring's 16 capsules against the scene), at 400 configurations along the
//    default plan, through Bullet's btGjkPairDetector (CollisionModel::Distance, what ringtoss
//    uses) and through FCL 0.7 (fcl::distance, signed, libccd GJK/EPA) on the same primitives.
//    The two must agree (sanity, printed): distances above 1 mm within 0.2 mm.
// 2. CheckMotionClearance of the whole default plan, and PlanToss of the same plan, in the same
//    run: the check's share of a plan.
// 3. Transit repairs on the trials' targets: how often the planner needs OMPL (`trials 200
//    --seed 1`'s targets), and the time of each repair (median, p95).
//
// Run: build/tests/bench/collision_bench (Release). About a minute on 2 cores.

#include <fcl/fcl.h>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "core/experiments/sweep.h"
#include "core/experiments/trials.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/bullet_convert.h"
#include "core/physics/ring_shape.h"
#include "core/planning/plan_clearance.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::max<size_t>(rank, 1) - 1];
}

// FCL objects for the same bodies: primitives from the URDF and the scene, the ring's capsules.
struct FclBody {
  std::vector<std::pair<std::shared_ptr<fcl::CollisionGeometryd>, Eigen::Isometry3d>> shapes;  // X_BS
};

std::shared_ptr<fcl::CollisionGeometryd> FclShape(const CollisionShape& s) {
  switch (s.type) {
    case ShapeType::kBox: return std::make_shared<fcl::Boxd>(s.box_size_m.x(), s.box_size_m.y(), s.box_size_m.z());
    case ShapeType::kCylinder: return std::make_shared<fcl::Cylinderd>(s.radius_m, s.length_m);
    case ShapeType::kSphere: return std::make_shared<fcl::Sphered>(s.radius_m);
    case ShapeType::kCapsule: return std::make_shared<fcl::Capsuled>(s.radius_m, s.length_m);
  }
  return nullptr;
}

struct Peers {
  LoadedScene loaded = LoadSceneFile(std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml");
  CollisionModel model{loaded.scene, loaded.robot};
  std::vector<FclBody> fcl_bodies;
  RingCollisionShape ring = BuildRingCollisionShape(loaded.scene.ring, RingShapeOptions{});

  Peers() {
    const Scene& scene = loaded.scene;
    for (const CollisionBody& b : model.bodies()) {
      FclBody f;
      if (b.role == CollisionRole::kRobotLink) {
        for (const CollisionShape& s : loaded.robot.links()[b.link].collisions) f.shapes.push_back({FclShape(s), s.X_LS});
      } else if (b.name == "platform") {
        f.shapes.push_back({std::make_shared<fcl::Boxd>(scene.platform.size_m.x(), scene.platform.size_m.y(),
                                                        scene.platform.size_m.z()),
                            Eigen::Isometry3d::Identity()});
      } else if (b.name == "peg") {
        f.shapes.push_back({std::make_shared<fcl::Cylinderd>(scene.peg.radius_m, scene.peg.length_m),
                            Eigen::Isometry3d::Identity()});
      } else if (b.name == "ring") {
        const btCompoundShape& c = *ring.compound;
        for (int i = 0; i < c.getNumChildShapes(); ++i) {
          const auto* cap = static_cast<const btCapsuleShape*>(c.getChildShape(i));
          // Bullet's capsule runs along its local y; FCL's along z.
          Eigen::Isometry3d X = ToEigen(c.getChildTransform(i));
          X.linear() = X.linear() * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
          f.shapes.push_back({std::make_shared<fcl::Capsuled>(cap->getRadius(), 2.0 * cap->getHalfHeight()), X});
        }
      } else if (b.name == "ground") {
        // FCL's signed distance has no libccd support function for a half-space (it crashes): a
        // 40 x 40 x 2 m box whose top is the ground.
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation().z() = scene.ground.height_m - 1.0;
        f.shapes.push_back({std::make_shared<fcl::Boxd>(40.0, 40.0, 2.0), X});
      }
      fcl_bodies.push_back(std::move(f));
    }
  }

  double FclDistance(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB) const {
    fcl::DistanceRequestd request;
    request.enable_signed_distance = true;
    request.enable_nearest_points = true;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [ga, Xa] : fcl_bodies[a].shapes) {
      for (const auto& [gb, Xb] : fcl_bodies[b].shapes) {
        const fcl::CollisionObjectd oa(ga, fcl::Transform3d(X_WA * Xa));
        const fcl::CollisionObjectd ob(gb, fcl::Transform3d(X_WB * Xb));
        fcl::DistanceResultd result;
        fcl::distance(&oa, &ob, request, result);
        best = std::min(best, result.min_distance);
      }
    }
    return best;
  }
};

struct Query {
  int a, b;
  Eigen::Isometry3d X_WA, X_WB;
};

int Main() {
  Peers peers;
  const Scene& scene = peers.loaded.scene;
  const RobotModel& robot = peers.loaded.robot;
  const Eigen::VectorXd q_start = InitialPositions(scene, robot);
  TossPlanOptions options;
  const TossPlan plan = PlanToss(scene, robot, q_start, options);
  const JointTrajectory traj = plan.Trajectory(robot);

  // The queries: every checked pair at 400 instants along the plan (the ring held in between).
  std::vector<Query> queries;
  const CollisionModel& m = peers.model;
  const MotionToCheck motion = TossPlanMotion(scene, robot, plan, traj, q_start, options.min_clearance_m);
  for (int i = 0; i < 400; ++i) {
    const double t = plan.end_time_s * (i + 0.5) / 400.0;
    Eigen::VectorXd q = q_start;
    const JointSample s = traj.Sample(t);
    for (int j = 0; j < traj.num_joints(); ++j) q(traj.q_indices()[j]) = s.q(j);
    const auto X_WL = ComputeLinkPoses(robot, q, scene.robot.X_WBase);
    const bool held = t >= motion.held->attached_s && t < motion.held->release_s;
    const std::optional<Eigen::Isometry3d> X_WHeld =
        held ? std::optional(X_WL[motion.held->hand_link] * motion.held->X_LH) : std::nullopt;
    auto pose = [&](int b) { return m.BodyPose(b, X_WL, X_WHeld); };
    const auto& rb = m.robot_bodies();
    for (size_t x = 0; x < rb.size(); ++x) {
      for (int st : m.static_bodies()) {
        if (!m.IsAllowed(rb[x], st)) queries.push_back({rb[x], st, pose(rb[x]), pose(st)});
      }
      for (size_t y = x + 1; y < rb.size(); ++y) {
        if (!m.IsAllowed(rb[x], rb[y])) queries.push_back({rb[x], rb[y], pose(rb[x]), pose(rb[y])});
      }
    }
    if (held) {
      for (int st : m.static_bodies()) queries.push_back({m.thrown_body(), st, pose(m.thrown_body()), pose(st)});
    }
  }
  // Sanity: the two libraries agree.
  double worst = 0.0;
  int compared = 0;
  for (const Query& q : queries) {
    const double db = m.Distance(q.a, q.X_WA, q.b, q.X_WB).distance_m;
    const double df = peers.FclDistance(q.a, q.X_WA, q.b, q.X_WB);
    if (db > 1e-3 && df > 1e-3) {
      worst = std::max(worst, std::abs(db - df));
      ++compared;
    }
  }
  std::printf("distance queries per round: %zu (400 instants of the default plan)\n", queries.size());
  std::printf("sanity: Bullet and FCL agree within %.3g m over %d separated pairs (%s)\n", worst, compared,
              worst < 2e-4 ? "ok" : "FAILED");
  // Interleaved rounds.
  std::vector<double> ratios, bullet_us, fcl_us;
  volatile double sink = 0.0;
  for (int round = 0; round < 7; ++round) {
    const auto t0 = Clock::now();
    for (const Query& q : queries) sink = sink + m.Distance(q.a, q.X_WA, q.b, q.X_WB).distance_m;
    const auto t1 = Clock::now();
    for (const Query& q : queries) sink = sink + peers.FclDistance(q.a, q.X_WA, q.b, q.X_WB);
    const auto t2 = Clock::now();
    const double b = Seconds(t0, t1), f = Seconds(t1, t2);
    bullet_us.push_back(1e6 * b / queries.size());
    fcl_us.push_back(1e6 * f / queries.size());
    ratios.push_back(f / b);
  }
  std::printf("per query: Bullet %.2f us, FCL %.2f us (medians of 7 rounds); FCL / Bullet time: median %.2f "
              "(range %.2f-%.2f)\n",
              Median(bullet_us), Median(fcl_us), Median(ratios), *std::min_element(ratios.begin(), ratios.end()),
              *std::max_element(ratios.begin(), ratios.end()));

  // 2. The whole plan's check against planning it, interleaved.
  std::vector<double> check_s, plan_s, shares;
  long long queries_made = 0;
  for (int round = 0; round < 5; ++round) {
    const auto t0 = Clock::now();
    const ClearanceReport r = CheckMotionClearance(m, robot, motion);
    const auto t1 = Clock::now();
    const TossPlan again = PlanToss(scene, robot, q_start, options);
    const auto t2 = Clock::now();
    queries_made = r.distance_queries;
    check_s.push_back(Seconds(t0, t1));
    plan_s.push_back(Seconds(t1, t2));
    shares.push_back(Seconds(t0, t1) / Seconds(t1, t2));
    sink = sink + again.end_time_s;
  }
  std::printf("whole-plan clearance check: %.2f ms median (%lld distance queries, %.1f s of plan); PlanToss "
              "%.1f ms median; one check is %.1f %% of a plan (median of 5 interleaved rounds)\n",
              1e3 * Median(check_s), queries_made, plan.end_time_s, 1e3 * Median(plan_s), 100.0 * Median(shares));

  // 3. Repairs over the trials' targets.
  const std::vector<BaseOffset> offsets = DrawTrialOffsets(DefaultTrialBand(), 1, 200);
  int planned = 0, failed = 0, repaired_plans = 0, repairs = 0;
  std::vector<double> repair_s;
  for (const BaseOffset& o : offsets) {
    Scene s = scene;
    MoveTarget(s, o);
    try {
      const TossPlan p = PlanToss(s, robot, q_start, options);
      ++planned;
      if (p.transit_repairs > 0) ++repaired_plans;
      repairs += p.transit_repairs;
      for (double d : p.transit_repair_durations_s) repair_s.push_back(d);
    } catch (const PlanError&) {
      ++failed;
    }
  }
  std::printf("trials 200 --seed 1 targets: %d planned, %d refused; %d plans needed OMPL (%d transit repairs)",
              planned, failed, repaired_plans, repairs);
  if (!repair_s.empty()) {
    std::printf("; time per repair: median %.1f ms, p95 %.1f ms", 1e3 * Median(repair_s), 1e3 * Percentile(repair_s, 0.95));
  }
  std::printf("\n");
  return worst < 2e-4 ? 0 : 1;
}

}  // namespace
}  // namespace ringtoss

int main() { return ringtoss::Main(); }
