// Pose IK benchmark, TRAC-IK's protocol, on scenes/models/iiwa14_wsg50.urdf (chain iiwa_link_0 →
// FRAME, default iiwa_link_7):
//   POSES joint configurations drawn uniformly inside the limits (std::mt19937_64, fixed seed)
//   → FK → full 6-D pose IK, tolerance 1e-5 (position m, orientation rad), 5 ms budget, seeded
//   from the nominal pose (mid-limits: q = 0 on the iiwa, a singularity). Reported: success rate,
//   mean and median time per pose; a failure counts at the time it used.
// Solvers, each on the same poses in the same process:
//   ours         PoseIkSolver (core/ik), with restarts (its default) and without (max_attempts 1)
//   kdl-nrjl     KDL ChainIkSolverPos_NR_JL (pinv velocity solver, 100 iterations)
//   kdl-lma      KDL ChainIkSolverPos_LMA (unit weights, 500 iterations)
// each KDL solver once from the nominal seed and with random restarts inside the same budget
// (RR). Every KDL answer is checked with our FK and error measure (both tolerances), and must lie
// inside the joint limits: LMA ignores them, so its answer is first wrapped by multiples of 2π into
// the limits where that is possible (same pose), else it counts as a miss (RR: restart).
// The solvers run interleaved in blocks of BLOCK poses (A B A B ...), so drift of the machine's
// speed hits them alike; the speed ratio quoted is the median over blocks of mean(ours) /
// mean(peer RR) in that block.
//
// Usage: ik_bench [--poses N] [--block N] [--frame LINK] [--timeout-ms M] [--algorithms]
//   --algorithms also times every IkAlgorithm (ours, with restarts) on the same poses.
// Needs a Release build; KDL is optional (RINGTOSS_BENCH_WITH_KDL).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/ik/pose_ik.h"
#include "core/kinematics/kinematics.h"
#include "core/model/robot_model.h"

#ifdef RINGTOSS_BENCH_WITH_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif

namespace ringtoss {
namespace {

using Clock = std::chrono::steady_clock;
using Eigen::Isometry3d;
using Eigen::VectorXd;

constexpr const char* kUrdfPath = RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf";
constexpr double kTol = 1e-5;
constexpr std::uint64_t kPoseSeed = 20240604;
constexpr double kTwoPi = 6.283185307179586;

struct Settings {
  int poses = 10000;
  int block = 500;
  std::string frame = "iiwa_link_7";
  double timeout_ms = 5.0;
  bool algorithms = false;
};

// One solve: true when solved (inside the limits, within both tolerances).
using SolveFn = std::function<bool(const Isometry3d& X_WT)>;

struct Tally {
  std::string name;
  SolveFn solve;
  std::vector<double> times_ms{};  // one per pose, in pose order
  int solved = 0;
  std::vector<double> block_means{};
  std::vector<int> failures{};  // pose indices

  void RunBlock(const std::vector<Isometry3d>& targets, int begin, int end) {
    double sum = 0.0;
    for (int i = begin; i < end; ++i) {
      const Clock::time_point t0 = Clock::now();
      const bool ok = solve(targets[i]);
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      times_ms.push_back(ms);
      sum += ms;
      solved += ok ? 1 : 0;
      if (!ok) failures.push_back(i);
    }
    block_means.push_back(sum / (end - begin));
  }
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

void PrintRow(const Tally& t) {
  std::printf("%-22s %9.2f %%  mean %8.4f ms  median %8.4f ms  (%d/%zu)\n", t.name.c_str(),
              100.0 * t.solved / static_cast<double>(t.times_ms.size()), Mean(t.times_ms), Median(t.times_ms),
              t.solved, t.times_ms.size());
}

// Wraps revolute angles by multiples of 2π into [lower, upper] where possible.
void WrapIntoLimits(VectorXd& q, const VectorXd& lower, const VectorXd& upper) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q(i))) continue;
    while (q(i) > upper(i) && q(i) - kTwoPi >= lower(i)) q(i) -= kTwoPi;
    while (q(i) < lower(i) && q(i) + kTwoPi <= upper(i)) q(i) += kTwoPi;
  }
}

bool InsideLimits(const VectorXd& q, const VectorXd& lower, const VectorXd& upper) {
  return q.allFinite() && (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
}

int Run(const Settings& s) {
  const RobotModel model = RobotModel::FromUrdfFile(kUrdfPath);
  const int link = model.GetLinkIndex(s.frame);
  PoseIkSolver solver(model, {.link = link});
  const std::vector<int>& chain = solver.chain();
  const int n = static_cast<int>(chain.size());
  const VectorXd lower_all = model.lower_limits(), upper_all = model.upper_limits();
  VectorXd lower(n), upper(n), nominal(n);
  for (int k = 0; k < n; ++k) {
    lower(k) = lower_all(chain[k]);
    upper(k) = upper_all(chain[k]);
    nominal(k) = model.nominal_positions()(chain[k]);
  }
  const VectorXd q_base = model.nominal_positions();  // joints off the chain stay here

  // The poses.
  std::mt19937_64 pose_rng(kPoseSeed);
  std::vector<Isometry3d> targets;
  targets.reserve(s.poses);
  for (int p = 0; p < s.poses; ++p) {
    VectorXd q = q_base;
    for (int k = 0; k < n; ++k) q(chain[k]) = std::uniform_real_distribution<double>(lower(k), upper(k))(pose_rng);
    targets.push_back(ComputeLinkPose(model, q, link));
  }

  PoseIkOptions options;
  options.tol_m = kTol;
  options.tol_rad = kTol;
  options.timeout_ms = s.timeout_ms;
  options.seed = IkSeed::kNominal;
  std::uint64_t restart_seed = 1;
  auto ours = [&](IkAlgorithm algorithm, int max_attempts) {
    return [&, algorithm, max_attempts](const Isometry3d& X_WT) {
      PoseIkOptions o = options;
      o.algorithm = algorithm;
      o.max_attempts = max_attempts;
      o.rng_seed = restart_seed++;
      const PoseIkResult r = solver.Solve(X_WT, q_base, o);
      VectorXd q(n);
      for (int k = 0; k < n; ++k) q(k) = r.q(chain[k]);
      return r.solved && InsideLimits(q, lower, upper);
    };
  };
  // Independent check of any answer: our FK and error measure, inside the limits.
  auto check = [&](const VectorXd& q_chain, const Isometry3d& X_WT) {
    if (!InsideLimits(q_chain, lower, upper)) return false;
    VectorXd q = q_base;
    for (int k = 0; k < n; ++k) q(chain[k]) = q_chain(k);
    const PoseIkErrors e = solver.Errors(X_WT, ComputeLinkPose(model, q, link), options);
    return e.position_m <= kTol && e.orientation_rad <= kTol;
  };

  std::vector<Tally> tallies;
  const IkAlgorithm kDefault = PoseIkOptions{}.algorithm;
  tallies.push_back({.name = "ours (restarts)", .solve = ours(kDefault, 0)});
  const std::size_t kOurs = 0;
  std::size_t peer = 0;

#ifdef RINGTOSS_BENCH_WITH_KDL
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(kUrdfPath, tree)) {
    std::fprintf(stderr, "kdl_parser could not read %s\n", kUrdfPath);
    return 1;
  }
  KDL::Chain kdl_chain;
  if (!tree.getChain(model.links()[model.root_link()].name, s.frame, kdl_chain) ||
      static_cast<int>(kdl_chain.getNrOfJoints()) != n) {
    std::fprintf(stderr, "KDL chain to %s does not match ours\n", s.frame.c_str());
    return 1;
  }
  KDL::JntArray kdl_lower(n), kdl_upper(n), kdl_nominal(n);
  for (int k = 0; k < n; ++k) {
    kdl_lower(k) = lower(k);
    kdl_upper(k) = upper(k);
    kdl_nominal(k) = nominal(k);
  }
  KDL::ChainFkSolverPos_recursive kdl_fk(kdl_chain);
  KDL::ChainIkSolverVel_pinv kdl_vel(kdl_chain);
  // eps per twist component: 1e-5/√3 so that its success implies both norms within 1e-5.
  KDL::ChainIkSolverPos_NR_JL kdl_nrjl(kdl_chain, kdl_lower, kdl_upper, kdl_fk, kdl_vel, 100, kTol / std::sqrt(3.0));
  Eigen::Matrix<double, 6, 1> unit_weights = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA kdl_lma(kdl_chain, unit_weights, kTol, 500, 1e-15);
  std::mt19937_64 kdl_rng(7);
  auto to_kdl = [](const Isometry3d& X) {
    KDL::Frame f;
    for (int r = 0; r < 3; ++r) {
      f.p(r) = X.translation()(r);
      for (int c = 0; c < 3; ++c) f.M(r, c) = X.linear()(r, c);
    }
    return f;
  };
  auto random_seed = [&](KDL::JntArray& q) {
    for (int k = 0; k < n; ++k) q(k) = std::uniform_real_distribution<double>(lower(k), upper(k))(kdl_rng);
  };
  // One KDL solver with or without restarts.
  auto kdl = [&](KDL::ChainIkSolverPos& ik, bool wrap, bool restarts) {
    return [&, wrap, restarts](const Isometry3d& X_WT) {
      const Clock::time_point deadline =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(s.timeout_ms));
      const KDL::Frame goal = to_kdl(X_WT);
      KDL::JntArray seed = kdl_nominal, out(n);
      while (true) {
        if (ik.CartToJnt(seed, goal, out) >= 0) {
          VectorXd q = out.data;
          if (wrap) WrapIntoLimits(q, lower, upper);
          if (check(q, X_WT)) return true;
        }
        if (!restarts || Clock::now() >= deadline) return false;
        random_seed(seed);
      }
    };
  };
  tallies.push_back({.name = "kdl-lma RR", .solve = kdl(kdl_lma, true, true)});
  peer = tallies.size() - 1;
  tallies.push_back({.name = "kdl-nrjl RR", .solve = kdl(kdl_nrjl, false, true)});
  tallies.push_back({.name = "kdl-lma (no restarts)", .solve = kdl(kdl_lma, true, false)});
  tallies.push_back({.name = "kdl-nrjl (no restarts)", .solve = kdl(kdl_nrjl, false, false)});
#else
  std::printf("(built without KDL: no peer)\n");
#endif
  tallies.push_back({.name = "ours (no restarts)", .solve = ours(kDefault, 1)});
  if (s.algorithms) {
    for (IkAlgorithm a : {IkAlgorithm::kLbfgs, IkAlgorithm::kSlsqp, IkAlgorithm::kSlsqpNearest, IkAlgorithm::kMma,
                          IkAlgorithm::kCcsaq, IkAlgorithm::kTnewton}) {
      if (a == kDefault) continue;
      tallies.push_back({.name = std::string("ours ") + IkAlgorithmName(a), .solve = ours(a, 0)});
    }
  }

  std::printf("ik_bench: %d poses of %s (chain of %d joints), tol %.0e m / rad, budget %.1f ms, nominal seed, "
              "blocks of %d\n",
              s.poses, s.frame.c_str(), n, kTol, s.timeout_ms, s.block);
  const Clock::time_point started = Clock::now();
  for (int begin = 0; begin < s.poses; begin += s.block) {
    const int end = std::min(s.poses, begin + s.block);
    for (Tally& t : tallies) t.RunBlock(targets, begin, end);
  }
  for (const Tally& t : tallies) PrintRow(t);
  for (const std::size_t i : {kOurs, peer}) {
    if (i == peer && peer == 0) continue;
    if (tallies[i].failures.empty()) continue;
    std::printf("%s failed on pose", tallies[i].name.c_str());
    for (std::size_t f = 0; f < std::min<std::size_t>(10, tallies[i].failures.size()); ++f) {
      std::printf(" %d", tallies[i].failures[f]);
    }
    std::printf(tallies[i].failures.size() > 10 ? " ...\n" : "\n");
  }
  if (peer != 0) {
    std::vector<double> ratios;
    for (std::size_t b = 0; b < tallies[kOurs].block_means.size(); ++b) {
      ratios.push_back(tallies[kOurs].block_means[b] / tallies[peer].block_means[b]);
    }
    std::printf("speed ratio ours / %s: median over %zu blocks %.3f (min %.3f, max %.3f)\n",
                tallies[peer].name.c_str(), ratios.size(), Median(ratios),
                *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()));
  }
  std::printf("total %.1f s\n", std::chrono::duration<double>(Clock::now() - started).count());
  return 0;
}

}  // namespace
}  // namespace ringtoss

int main(int argc, char** argv) {
  ringtoss::Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--poses" && has_value) {
      s.poses = std::atoi(argv[++i]);
    } else if (arg == "--block" && has_value) {
      s.block = std::atoi(argv[++i]);
    } else if (arg == "--frame" && has_value) {
      s.frame = argv[++i];
    } else if (arg == "--timeout-ms" && has_value) {
      s.timeout_ms = std::atof(argv[++i]);
    } else if (arg == "--algorithms") {
      s.algorithms = true;
    } else {
      std::fprintf(stderr, "usage: ik_bench [--poses N] [--block N] [--frame LINK] [--timeout-ms M] [--algorithms]\n");
      return 2;
    }
  }
  if (s.poses < 1 || s.block < 1 || !(s.timeout_ms >= 0.0)) {
    std::fprintf(stderr, "ik_bench: --poses and --block must be >= 1, --timeout-ms >= 0\n");
    return 2;
  }
  try {
    return ringtoss::Run(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ik_bench: %s\n", e.what());
    return 1;
  }
}
