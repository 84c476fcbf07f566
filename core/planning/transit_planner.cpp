#include "core/planning/transit_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/collision/motion_clearance.h"
#include "core/errors.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Planned with this much to spare (the plan's own check is the final word).
constexpr double kPlanningMargin_m = 1e-3;

// Draws from its own generator, so that a search is the same on every run and thread.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), gen_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (size_t i = 0; i < b.low.size(); ++i) s->values[i] = std::uniform_real_distribution<double>(b.low[i], b.high[i])(gen_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* c = near->as<ob::RealVectorStateSpace::StateType>();
    for (size_t i = 0; i < b.low.size(); ++i) {
      const double lo = std::max(b.low[i], c->values[i] - distance), hi = std::min(b.high[i], c->values[i] + distance);
      s->values[i] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(gen_) : lo;
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (size_t i = 0; i < b.low.size(); ++i) {
      s->values[i] = std::clamp(std::normal_distribution<double>(m->values[i], stddev)(gen_), b.low[i], b.high[i]);
    }
  }

 private:
  std::mt19937_64 gen_;
};

// The clearance of a configuration for the query, and the straight-line motion check.
class TransitChecker {
 public:
  explicit TransitChecker(const TransitQuery& q) : q_(q) {}

  double Clearance(const Eigen::VectorXd& q_full, double stop_below_m) const {
    ++checks_;
    ConfigurationQuery cq;
    cq.stop_below_m = stop_below_m;
    if (q_.holding) {
      cq.X_WThrown = ComputeLinkPose(*q_.robot, q_full, q_.hand_link, q_.X_WBase) * q_.X_LH;
      cq.thrown_touches_fingers = true;
      cq.hand_link = q_.hand_link;  // the palm's distance to the held ring does not change
    }
    const ClearanceEvent e = ConfigurationClearance(*q_.model, *q_.robot, q_full, q_.X_WBase, cq);
    return e.found() ? e.distance_m : std::numeric_limits<double>::infinity();
  }
  bool Valid(const Eigen::VectorXd& q_full, double thr_m) const { return Clearance(q_full, thr_m) >= thr_m; }

  // The straight line from a to b as a motion (linear in time over 1 s) for CheckMotionClearance:
  // conservative advancement per pair, each at its own speed bound.
  bool MotionClear(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double thr_m) const {
    ++checks_;
    const RobotModel& robot = *q_.robot;
    std::vector<std::string> names;
    for (int k : q_.arm_q_indices) names.push_back(robot.joints()[robot.movable_joints()[k]].name);
    const int n = static_cast<int>(q_.arm_q_indices.size());
    TrajectoryKnot k0, k1;
    k0.q.resize(n);
    k1.q.resize(n);
    for (int i = 0; i < n; ++i) {
      k0.q(i) = a(q_.arm_q_indices[i]);
      k1.q(i) = b(q_.arm_q_indices[i]);
    }
    k0.qd = k1.qd = k1.q - k0.q;  // cubic Hermite with these is the straight line
    k1.t_s = 1.0;
    const JointTrajectory line(robot, names, {k0, k1});
    MotionToCheck m;
    m.arm = &line;
    m.q_other = a;
    if (q_.holding) {
      HeldObjectSchedule held;
      held.hand_link = q_.hand_link;
      held.X_LH = q_.X_LH;
      held.approach_s = held.grasp_start_s = held.attached_s = held.lifted_s = -1.0;
      held.release_s = 2.0;
      m.held = held;
    }
    m.segments = {{"transit", 0.0, 1.0}};
    m.X_WBase = q_.X_WBase;
    m.time_step_s = 1.0;
    m.threshold_m = thr_m;
    return !CheckMotionClearance(*q_.model, robot, m).first_violation.found();
  }
  long long checks() const { return checks_; }

 private:
  const TransitQuery& q_;
  mutable long long checks_ = 0;
};

class StraightLineValidator : public ob::MotionValidator {
 public:
  StraightLineValidator(const ob::SpaceInformationPtr& si, std::function<bool(const ob::State*, const ob::State*)> check)
      : ob::MotionValidator(si), check_(std::move(check)) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = check_(s1, s2);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    // Only RRT-style extension asks where a motion stops being valid; RRTConnect copes with the start.
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;
    return false;
  }

 private:
  std::function<bool(const ob::State*, const ob::State*)> check_;
};

}  // namespace

bool TransitMoveClear(const TransitQuery& query, const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b) {
  const TransitChecker checker(query);
  return checker.MotionClear(q_a, q_b, query.min_clearance_m + kPlanningMargin_m);
}

std::optional<TransitResult> PlanTransit(const TransitQuery& query, const TransitOptions& options) {
  if (!query.model || !query.robot) throw InputError("transit: no model");
  const RobotModel& robot = *query.robot;
  const int n = static_cast<int>(query.arm_q_indices.size());
  if (query.q_from.size() != robot.num_positions() || query.q_to.size() != robot.num_positions() || n == 0) {
    throw InputError("transit: q needs one entry per joint");
  }
  const auto t_start = std::chrono::steady_clock::now();
  const double thr = query.min_clearance_m + kPlanningMargin_m;
  TransitChecker checker(query);
  auto full = [&](const Eigen::VectorXd& arm) {
    Eigen::VectorXd q = query.q_from;
    for (int i = 0; i < n; ++i) q(query.arm_q_indices[i]) = arm(i);
    return q;
  };
  auto arm = [&](const Eigen::VectorXd& q_full) {
    Eigen::VectorXd a(n);
    for (int i = 0; i < n; ++i) a(i) = q_full(query.arm_q_indices[i]);
    return a;
  };
  const Eigen::VectorXd a_from = arm(query.q_from), a_to = arm(query.q_to);
  TransitResult result;
  if (checker.MotionClear(full(a_from), full(a_to), thr)) {
    result.direct = true;
    result.waypoints_arm = {a_from, a_to};
    result.state_checks = checker.checks();
    result.duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return result;
  }
  // The ends themselves must be valid, or no search helps.
  if (!checker.Valid(full(a_from), thr) || !checker.Valid(full(a_to), thr)) return std::nullopt;

  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // core prints nothing
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = robot.joints()[robot.movable_joints()[query.arm_q_indices[i]]].limits;
    const double lo = std::isfinite(lim.lower) ? lim.lower + options.limit_margin_rad : -M_PI;
    const double hi = std::isfinite(lim.upper) ? lim.upper - options.limit_margin_rad : M_PI;
    bounds.setLow(i, std::min(lo, std::min(a_from(i), a_to(i))));
    bounds.setHigh(i, std::max(hi, std::max(a_from(i), a_to(i))));
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  auto to_arm = [n](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd a(n);
    for (int i = 0; i < n; ++i) a(i) = v->values[i];
    return a;
  };
  setup.setStateValidityChecker([&](const ob::State* s) { return checker.Valid(full(to_arm(s)), thr); });
  si->setMotionValidator(std::make_shared<StraightLineValidator>(
      si, [&](const ob::State* a, const ob::State* b) { return checker.MotionClear(full(to_arm(a)), full(to_arm(b)), thr); }));
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int i = 0; i < n; ++i) {
    start[i] = a_from(i);
    goal[i] = a_to(i);
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<og::RRTConnect>(si));
  setup.setup();
  const ob::PlannerTerminationCondition ptc([&] {
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return checker.checks() > options.max_states || elapsed_s > options.time_limit_s;
  });
  const ob::PlannerStatus status = setup.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  std::vector<Eigen::VectorXd> path;
  for (const ob::State* s : setup.getSolutionPath().getStates()) path.push_back(to_arm(s));
  path.front() = a_from;
  path.back() = a_to;
  // Shortcuts: from each kept waypoint, the farthest later one it reaches in a straight line.
  std::vector<Eigen::VectorXd> shortened{path.front()};
  for (size_t i = 0; i + 1 < path.size();) {
    size_t j = path.size() - 1;
    while (j > i + 1 && !checker.MotionClear(full(path[i]), full(path[j]), thr)) --j;
    shortened.push_back(path[j]);
    i = j;
  }
  result.waypoints_arm = std::move(shortened);
  result.state_checks = checker.checks();
  result.duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace ringtoss
