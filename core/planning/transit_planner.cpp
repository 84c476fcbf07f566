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

// Motions are checked to within this much of the clearance (the plan's own check, at the
// simulation's step, is the final word), and planned with this much to spare.
constexpr double kMotionSlack_m = 5e-4;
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
  explicit TransitChecker(const TransitQuery& q)
      : q_(q), levers_(JointLeverBounds(*q.model, *q.robot, q.holding ? q.hand_link : -1, q.X_LH)) {}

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

  // Conservative advancement from a to b: no pair closes more than (d − thr) between checks.
  bool MotionClear(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double thr_m) const {
    const Eigen::VectorXd dq = b - a;
    const double v = 2.0 * dq.cwiseAbs().dot(levers_);  // m per unit of the path parameter
    double s = 0.0;
    for (;;) {
      const Eigen::VectorXd q = a + s * dq;
      const double d = Clearance(q, thr_m);
      if (d < thr_m) return false;
      if (s >= 1.0 || v <= 0.0) return true;
      s = std::min(1.0, s + std::max(d - thr_m, kMotionSlack_m) / v);
    }
  }
  long long checks() const { return checks_; }

 private:
  const TransitQuery& q_;
  Eigen::VectorXd levers_;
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
