#include "core/collision/motion_clearance.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {
namespace {

// Between two checks a pair may close at most this fraction of its distance (the report's accuracy).
constexpr double kAdvanceFraction = 0.2;
// The thrown object rests on a static body it is this close to at its scene pose.
constexpr double kRestingContact_m = 1e-3;
// A pair just above the threshold is checked again after closing at most this much more: the
// guarantee is then "no pair closer than the threshold minus 0.1 mm between checks".
constexpr double kMinClosing_m = 1e-4;

// A joint moving a body, and the farthest the body's points are from the joint's origin.
struct Lever {
  int q_index = -1;
  double lever_m = 0.0;  // revolute: m per rad/s; prismatic: 1 (m/s per m/s)
};

// The joints between a link and the root, with levers to a sphere (centre in the link frame).
std::vector<Lever> ChainLevers(const RobotModel& robot, int link, const Eigen::Vector3d& centre_L, double radius_m) {
  std::vector<Lever> out;
  double reach_m = centre_L.norm() + radius_m;  // from the current link's origin
  int l = link;
  while (robot.links()[l].parent_joint >= 0) {
    const Joint& j = robot.joints()[robot.links()[l].parent_joint];
    if (j.q_index >= 0) out.push_back({j.q_index, j.type == JointType::kPrismatic ? 1.0 : reach_m});
    reach_m += j.X_PJ.translation().norm();
    l = j.parent_link;
  }
  return out;
}

double RelativeSpeedBound(const std::vector<Lever>& a, const std::vector<Lever>& b, const Eigen::VectorXd& qd_max) {
  // Joints common to both chains move both bodies rigidly together: only the others count.
  double v = 0.0;
  auto in = [](const std::vector<Lever>& chain, int q) {
    return std::any_of(chain.begin(), chain.end(), [&](const Lever& l) { return l.q_index == q; });
  };
  for (const Lever& l : a) {
    if (!in(b, l.q_index)) v += qd_max(l.q_index) * l.lever_m;
  }
  for (const Lever& l : b) {
    if (!in(a, l.q_index)) v += qd_max(l.q_index) * l.lever_m;
  }
  return v;
}

double FingerQAt(const std::vector<std::pair<double, double>>& path, double t_s) {
  if (t_s <= path.front().first) return path.front().second;
  if (t_s >= path.back().first) return path.back().second;
  const auto it = std::upper_bound(path.begin(), path.end(), t_s,
                                   [](double t, const std::pair<double, double>& p) { return t < p.first; });
  const auto& [t1, q1] = *it;
  const auto& [t0, q0] = *(it - 1);
  return t1 > t0 ? q0 + (q1 - q0) * (t_s - t0) / (t1 - t0) : q1;
}

// Lower bound on a pair's distance from the bodies' bounding spheres.
double SphereBound(const CollisionModel& model, int a, const Eigen::Isometry3d& X_WA, int b,
                   const Eigen::Isometry3d& X_WB) {
  const double ground_height_m = model.ground_height_m();
  const CollisionBody& A = model.bodies()[a];
  const CollisionBody& B = model.bodies()[b];
  if (B.role == CollisionRole::kGround) return (X_WA * A.bound_centre_B).z() - A.bound_radius_m - ground_height_m;
  if (A.role == CollisionRole::kGround) return (X_WB * B.bound_centre_B).z() - B.bound_radius_m - ground_height_m;
  return ((X_WA * A.bound_centre_B) - (X_WB * B.bound_centre_B)).norm() - A.bound_radius_m - B.bound_radius_m;
}

ClearanceEvent MakeEvent(const CollisionModel& model, int a, int b, double t_s, const BodyDistance& d) {
  ClearanceEvent e;
  e.distance_m = d.distance_m;
  e.t_s = t_s;
  e.body_a = a;
  e.body_b = b;
  e.name_a = model.bodies()[a].name;
  e.name_b = model.bodies()[b].name;
  e.p_W = 0.5 * (d.p_A_W + d.p_B_W);
  return e;
}

}  // namespace

ClearanceReport CheckMotionClearance(const CollisionModel& model, const RobotModel& robot, const MotionToCheck& m) {
  if (!m.arm) throw InputError("clearance check: no trajectory");
  if (!(m.time_step_s > 0.0) || !std::isfinite(m.time_step_s)) throw InputError("clearance check: time step must be > 0 s");
  if (!std::isfinite(m.threshold_m)) throw InputError("clearance check: the threshold must be finite");
  const int nq = robot.num_positions();
  if (m.q_other.size() != nq) throw InputError("clearance check: q_other needs one entry per joint");
  if (m.segments.empty()) throw InputError("clearance check: no segments");
  const double h = m.time_step_s;
  const double t0 = m.segments.front().start_time_s;
  const double t_end = m.segments.back().end_time_s;
  const long long K = static_cast<long long>(std::floor((t_end - t0) / h + 1e-9));
  if (K < 0 || K > 100'000'000) throw InputError("clearance check: segments out of order or too long for the step");

  // Every sample's q.
  Eigen::MatrixXd Q(nq, K + 2);
  const auto& arm_q = m.arm->q_indices();
  auto q_at = [&](double t_s, Eigen::Ref<Eigen::VectorXd> q) {
    q = m.q_other;
    const JointSample s = m.arm->Sample(t_s);
    for (size_t i = 0; i < arm_q.size(); ++i) q(arm_q[i]) = s.q(static_cast<Eigen::Index>(i));
    if (!m.finger_q_path.empty()) {
      const double qf = FingerQAt(m.finger_q_path, t_s);
      for (int k : m.finger_q_indices) q(k) = qf;
    }
  };
  std::vector<double> t_samples(K + 2);
  for (long long k = 0; k <= K; ++k) {
    t_samples[k] = t0 + k * h;
    q_at(t_samples[k], Q.col(k));
  }
  // The motion's last instant, when it is off the grid.
  long long last = K;
  if (t_end - t_samples[K] > 1e-9) {
    last = K + 1;
    t_samples[last] = t_end;
    q_at(t_end, Q.col(last));
  }

  // Levers of each body's chain; the thrown object's while held are the hand's.
  const auto& bodies = model.bodies();
  const int nb = static_cast<int>(bodies.size());
  std::vector<std::vector<Lever>> levers(nb);
  for (int b : model.robot_bodies()) levers[b] = ChainLevers(robot, bodies[b].link, bodies[b].bound_centre_B, bodies[b].bound_radius_m);
  const int thrown = model.thrown_body();
  std::vector<Lever> held_levers;
  if (m.held) {
    const CollisionBody& T = bodies[thrown];
    held_levers = ChainLevers(robot, m.held->hand_link, m.held->X_LH * T.bound_centre_B, T.bound_radius_m);
  }

  // The pairs, and what the thrown object rests on at the start.
  struct Pair {
    int a, b;
    bool with_thrown, resting_support, finger;
    bool gripper = false;  // a finger or a link rigid with the hand, against the thrown object
  };
  std::vector<Pair> pairs;
  const auto& rb = model.robot_bodies();
  for (size_t i = 0; i < rb.size(); ++i) {
    for (size_t j = i + 1; j < rb.size(); ++j) {
      if (model.IsAllowed(rb[i], rb[j]) || (bodies[rb[i]].world_fixed && bodies[rb[j]].world_fixed)) continue;
      pairs.push_back({rb[i], rb[j], false, false, false});
    }
    for (int s : model.static_bodies()) {
      if (!model.IsAllowed(rb[i], s)) pairs.push_back({rb[i], s, false, false, false});
    }
    if (!m.skip_thrown) {
      const bool finger = bodies[rb[i]].finger;
      const bool palm = m.held && bodies[rb[i]].rigid_group == model.RigidGroupOfLink(m.held->hand_link);
      pairs.push_back({rb[i], thrown, true, false, finger, finger || palm});
    }
  }
  for (int s : m.skip_thrown ? std::vector<int>{} : model.static_bodies()) {
    const bool resting =
        model.Distance(thrown, model.scene_pose(thrown), s, model.scene_pose(s)).distance_m <= kRestingContact_m;
    pairs.push_back({thrown, s, true, resting, false});
  }

  ClearanceReport report;
  std::vector<bool> pair_used(pairs.size(), false);
  std::vector<double> threshold(pairs.size(), m.threshold_m);
  // Finger speed from the path's slopes (per segment below).
  for (const MotionSegment& seg : m.segments) {
    SegmentClearance sc;
    sc.segment = seg;
    const long long k0 = std::clamp<long long>(static_cast<long long>(std::ceil((seg.start_time_s - t0) / h - 1e-9)), 0, last);
    long long k1 = std::clamp<long long>(static_cast<long long>(std::floor((seg.end_time_s - t0) / h + 1e-9)), 0, last);
    if (seg.end_time_s >= t_end - 1e-12) k1 = last;
    if (k1 < k0) {
      report.segments.push_back(sc);
      continue;
    }
    const double t_mid = 0.5 * (seg.start_time_s + seg.end_time_s);
    // Joint speed bounds over the segment: the samples' differences, and the trajectory's own qd
    // raised by what its acceleration can add within half a step of a sample.
    Eigen::VectorXd qd_max = Eigen::VectorXd::Zero(nq);
    for (long long k = std::max<long long>(k0, 1); k <= k1; ++k) {
      const double dt = t_samples[k] - t_samples[k - 1];
      if (dt > 0) qd_max = qd_max.cwiseMax((Q.col(k) - Q.col(k - 1)).cwiseAbs() / dt);
    }
    for (long long k = k0; k <= k1; ++k) {
      const JointSample s = m.arm->Sample(t_samples[k]);
      for (size_t i = 0; i < arm_q.size(); ++i) {
        const auto ii = static_cast<Eigen::Index>(i);
        const double qd = std::abs(s.qd(ii)) + 0.5 * h * (s.qdd.size() ? std::abs(s.qdd(ii)) : 0.0);
        qd_max(arm_q[i]) = std::max(qd_max(arm_q[i]), qd);
      }
    }
    // Active pairs and their speed bounds.
    const bool held_now = m.held && t_mid >= m.held->attached_s && t_mid < m.held->release_s;
    const bool flying = m.held && t_mid >= m.held->release_s;
    std::vector<int> active;
    std::vector<double> speed(pairs.size(), 0.0);
    for (size_t p = 0; p < pairs.size(); ++p) {
      const Pair& pr = pairs[p];
      threshold[p] = m.threshold_m;
      if (pr.with_thrown) {
        if (flying) continue;
        if (pr.finger && m.held && t_mid >= m.held->grasp_start_s) continue;
        if (pr.resting_support && (!m.held || t_mid < m.held->lifted_s)) continue;
        // The gripper closes in on what it grasps: from the approach it must only not touch it.
        if (pr.gripper && m.held && t_mid >= m.held->approach_s && t_mid < m.held->release_s) threshold[p] = 0.0;
      }
      const std::vector<Lever> none;
      auto chain = [&](int b) -> const std::vector<Lever>& {
        if (b == thrown) return held_now ? held_levers : none;
        return bodies[b].role == CollisionRole::kRobotLink ? levers[b] : none;
      };
      speed[p] = RelativeSpeedBound(chain(pr.a), chain(pr.b), qd_max);
      if (speed[p] == 0.0 && bodies[pr.a].role != CollisionRole::kRobotLink && pr.b != thrown && pr.a != thrown) continue;
      active.push_back(static_cast<int>(p));
      pair_used[p] = true;
    }
    // Event-driven in continuous time: each pair is due again when its bound allows; times a step
    // or more ahead snap back to the sample grid (most checks then share one forward kinematics).
    std::vector<double> due(pairs.size(), 0.0);
    for (int p : active) due[p] = t_samples[k0];
    const double seg_end_s = t_samples[k1];
    ClearanceEvent lowest_bound;  // the nearest sphere bound that no exact query saw, for the report
    Eigen::VectorXd q_t(nq);
    for (;;) {
      double t = std::numeric_limits<double>::infinity();
      for (int p : active) t = std::min(t, due[p]);
      if (!(t <= seg_end_s + 1e-12)) break;
      const double k_real = (t - t0) / h;
      const long long k_near = std::llround(k_real);
      if (std::abs(k_real - double(k_near)) < 1e-9 && k_near <= last) {
        q_t = Q.col(k_near);
      } else {
        q_at(t, q_t);
      }
      const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(robot, q_t, m.X_WBase);
      const std::optional<Eigen::Isometry3d> X_WHeld =
          held_now ? std::optional(X_WL[m.held->hand_link] * m.held->X_LH) : std::nullopt;
      auto pose = [&](int b) { return model.BodyPose(b, X_WL, X_WHeld); };
      for (int p : active) {
        if (due[p] > t + 1e-12) continue;
        const Pair& pr = pairs[p];
        const Eigen::Isometry3d Xa = pose(pr.a), Xb = pose(pr.b);
        const double bound_m = SphereBound(model, pr.a, Xa, pr.b, Xb);
        double d_m = bound_m;
        // Far apart: the spheres' bound is enough to advance (no query).
        const double thr = threshold[p];
        const bool exact = bound_m < thr + 0.05 || bound_m < sc.min.distance_m || thr < m.threshold_m;
        if (exact) {
          const BodyDistance d = model.Distance(pr.a, Xa, pr.b, Xb);
          ++report.distance_queries;
          d_m = d.distance_m;
          if (thr < m.threshold_m) {  // the gripper closing in: reported apart
            if (d_m < report.gripper_min.distance_m) report.gripper_min = MakeEvent(model, pr.a, pr.b, t, d);
          } else if (d_m < sc.min.distance_m) {
            sc.min = MakeEvent(model, pr.a, pr.b, t, d);
          }
          if (d_m < thr && !report.first_violation.found()) report.first_violation = MakeEvent(model, pr.a, pr.b, t, d);
        } else {
          ++report.bound_queries;
          if (bound_m < lowest_bound.distance_m) {
            lowest_bound.distance_m = bound_m;
            lowest_bound.t_s = t;
            lowest_bound.body_a = pr.a;
            lowest_bound.body_b = pr.b;
          }
        }
        if (speed[p] <= 0.0) {
          due[p] = std::numeric_limits<double>::infinity();  // nothing moves this pair in the segment
          continue;
        }
        // Below the threshold a violation is already found: its depth is followed at the step.
        double advance_s = h;
        if (d_m >= thr) {
          const double closing_m = std::max(std::min(d_m - thr, kAdvanceFraction * d_m), kMinClosing_m);
          advance_s = closing_m / speed[p];
        }
        double next_s = t + advance_s;
        if (advance_s >= h) next_s = t0 + std::floor((next_s - t0) / h + 1e-9) * h;
        due[p] = next_s > seg_end_s && t < seg_end_s - 1e-12 ? seg_end_s : next_s;
      }
    }
    // A segment whose pairs were all far: its minimum from an exact query at the nearest bound.
    if (lowest_bound.found() && lowest_bound.distance_m < sc.min.distance_m) {
      q_at(lowest_bound.t_s, q_t);
      const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(robot, q_t, m.X_WBase);
      const std::optional<Eigen::Isometry3d> X_WHeld =
          held_now ? std::optional(X_WL[m.held->hand_link] * m.held->X_LH) : std::nullopt;
      auto pose = [&](int b) { return model.BodyPose(b, X_WL, X_WHeld); };
      const int a = lowest_bound.body_a, b = lowest_bound.body_b;
      const BodyDistance d = model.Distance(a, pose(a), b, pose(b));
      ++report.distance_queries;
      if (d.distance_m < sc.min.distance_m) sc.min = MakeEvent(model, a, b, lowest_bound.t_s, d);
    }
    if (sc.min.distance_m < report.min.distance_m) report.min = sc.min;
    report.segments.push_back(sc);
  }
  report.pairs = std::count(pair_used.begin(), pair_used.end(), true);
  return report;
}

ClearanceEvent ConfigurationClearance(const CollisionModel& model, const RobotModel& robot, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const ConfigurationQuery& query) {
  const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(robot, q, X_WBase);
  const auto& bodies = model.bodies();
  const int thrown = model.thrown_body();
  auto pose = [&](int b) { return model.BodyPose(b, X_WL, query.X_WThrown); };
  ClearanceEvent best;
  // true: stop (a pair below stop_below_m).
  auto check = [&](int a, int b) {
    const Eigen::Isometry3d Xa = pose(a), Xb = pose(b);
    if (SphereBound(model, a, Xa, b, Xb) >= best.distance_m) return false;
    const BodyDistance d = model.Distance(a, Xa, b, Xb);
    if (d.distance_m < best.distance_m) best = MakeEvent(model, a, b, 0.0, d);
    return best.distance_m < query.stop_below_m;
  };
  const auto& rb = model.robot_bodies();
  for (size_t i = 0; i < rb.size(); ++i) {
    if (query.scene) {
      for (int s : model.static_bodies()) {
        if (!model.IsAllowed(rb[i], s) && check(rb[i], s)) return best;
      }
    }
    const bool rigid_with_hand = query.hand_link >= 0 && bodies[rb[i]].rigid_group == model.RigidGroupOfLink(query.hand_link);
    if (query.thrown && !(query.thrown_touches_fingers && bodies[rb[i]].finger) && !rigid_with_hand &&
        check(rb[i], thrown)) {
      return best;
    }
    if (query.self) {
      for (size_t j = i + 1; j < rb.size(); ++j) {
        if (model.IsAllowed(rb[i], rb[j]) || (bodies[rb[i]].world_fixed && bodies[rb[j]].world_fixed)) continue;
        if (check(rb[i], rb[j])) return best;
      }
    }
  }
  if (query.thrown && query.X_WThrown) {
    for (int s : model.static_bodies()) {
      if (check(thrown, s)) return best;
    }
  }
  return best;
}

Eigen::VectorXd JointLeverBounds(const CollisionModel& model, const RobotModel& robot, int hand_link,
                                 const Eigen::Isometry3d& X_LH) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(robot.num_positions());
  auto add = [&](const std::vector<Lever>& chain) {
    for (const Lever& l : chain) out(l.q_index) = std::max(out(l.q_index), l.lever_m);
  };
  for (int b : model.robot_bodies()) {
    const CollisionBody& body = model.bodies()[b];
    add(ChainLevers(robot, body.link, body.bound_centre_B, body.bound_radius_m));
  }
  if (hand_link >= 0) {
    const CollisionBody& T = model.bodies()[model.thrown_body()];
    add(ChainLevers(robot, hand_link, X_LH * T.bound_centre_B, T.bound_radius_m));
  }
  return out;
}

}  // namespace ringtoss
