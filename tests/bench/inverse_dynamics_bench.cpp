// Inverse dynamics of scenes/models/iiwa14_wsg50.urdf: InverseDynamics::Compute on the whole robot
// (9 positions) and on the arm alone (7, fingers cut out of the URDF), the CRBA mass matrix, and,
// when the build found KDL (RINGTOSS_BENCH_WITH_KDL), KDL's ChainIdSolver_RNE on the 7-joint chain
// iiwa_link_0 → wsg_grasp_frame, TreeIdSolver_RNE on the whole tree and ChainDynParam::JntToMass.
// States cycle through a pool of random ones inside the limits.
//
// Heap allocations per call are counted by interposing malloc (glibc only) and reported as the
// counter heap_allocs_per_call: 0 for Compute.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/common/arm_only_urdf.h"
#include "core/dynamics/inverse_dynamics.h"
#include "core/model/robot_model.h"

#ifdef RINGTOSS_BENCH_WITH_KDL
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif

#if defined(__GLIBC__)
// Counting malloc: forwards to glibc's, so free() and the other entry points stay consistent.
extern "C" void* __libc_malloc(std::size_t size);
namespace {
std::atomic<long> g_malloc_calls{0};
}
extern "C" void* malloc(std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#define RINGTOSS_COUNTS_MALLOC 1
#endif

namespace ringtoss {
namespace {

using Eigen::VectorXd;

constexpr const char* kUrdfPath = RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf";
constexpr int kPoolSize = 256;
constexpr double kGravity = -9.81;

using test::ArmOnlyUrdf;
using test::ReadFile;

struct State {
  VectorXd q, qd, qdd;
};

std::vector<State> StatePool(const RobotModel& model) {
  std::mt19937 rng(42);
  std::vector<State> pool(kPoolSize);
  const int n = model.num_positions();
  for (State& s : pool) {
    s.q.resize(n);
    s.qd.resize(n);
    s.qdd.resize(n);
    for (int i = 0; i < n; ++i) {
      s.q(i) = std::uniform_real_distribution<double>(model.lower_limits()(i), model.upper_limits()(i))(rng);
      s.qd(i) = std::uniform_real_distribution<double>(-model.velocity_limits()(i), model.velocity_limits()(i))(rng);
      s.qdd(i) = std::uniform_real_distribution<double>(-10.0, 10.0)(rng);
    }
  }
  return pool;
}

const RobotModel& FullModel() {
  static const RobotModel model = RobotModel::FromUrdfString(ReadFile(kUrdfPath), "iiwa14_wsg50.urdf");
  return model;
}

const RobotModel& ArmModel() {
  static const RobotModel model = RobotModel::FromUrdfString(ArmOnlyUrdf(ReadFile(kUrdfPath)), "arm_only.urdf");
  return model;
}

void BenchCompute(benchmark::State& state, const RobotModel& model) {
  InverseDynamics dynamics(model);
  const std::vector<State> pool = StatePool(model);
  const Eigen::Vector3d gravity_W(0, 0, kGravity);
  const Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  // Into a τ the caller keeps (the control loop's form; Compute's by-value form allocates it).
  VectorXd tau(model.num_positions());
#ifdef RINGTOSS_COUNTS_MALLOC
  const long before = g_malloc_calls.load();
  for (const State& s : pool) {
    dynamics.Compute(s.q, s.qd, s.qdd, gravity_W, X_WB, tau);
    benchmark::DoNotOptimize(tau.data());
  }
  state.counters["heap_allocs_per_call"] = static_cast<double>(g_malloc_calls.load() - before) / kPoolSize;
#endif
  std::size_t i = 0;
  for (auto _ : state) {
    const State& s = pool[i++ % kPoolSize];
    dynamics.Compute(s.q, s.qd, s.qdd, gravity_W, X_WB, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}

void BM_InverseDynamics_Compute_9dof(benchmark::State& state) { BenchCompute(state, FullModel()); }
void BM_InverseDynamics_Compute_7dofArm(benchmark::State& state) { BenchCompute(state, ArmModel()); }

void BM_InverseDynamics_MassMatrix_9dof(benchmark::State& state) {
  InverseDynamics dynamics(FullModel());
  const std::vector<State> pool = StatePool(FullModel());
#ifdef RINGTOSS_COUNTS_MALLOC
  // MassMatrix returns a new matrix: at least 1 (also shows the counter counts).
  const long before = g_malloc_calls.load();
  for (const State& s : pool) benchmark::DoNotOptimize(dynamics.MassMatrix(s.q).data());
  state.counters["heap_allocs_per_call"] = static_cast<double>(g_malloc_calls.load() - before) / kPoolSize;
#endif
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::MatrixXd M = dynamics.MassMatrix(pool[i++ % kPoolSize].q);
    benchmark::DoNotOptimize(M.data());
  }
}

BENCHMARK(BM_InverseDynamics_Compute_9dof);
BENCHMARK(BM_InverseDynamics_Compute_7dofArm);
BENCHMARK(BM_InverseDynamics_MassMatrix_9dof);

#ifdef RINGTOSS_BENCH_WITH_KDL

const KDL::Tree& Tree() {
  static const KDL::Tree tree = [] {
    KDL::Tree t;
    if (!kdl_parser::treeFromFile(kUrdfPath, t)) throw std::runtime_error("kdl_parser failed");
    return t;
  }();
  return tree;
}

KDL::Chain ArmChain() {
  KDL::Chain chain;
  if (!Tree().getChain("iiwa_link_0", "wsg_grasp_frame", chain)) throw std::runtime_error("no KDL chain");
  return chain;
}

// KDL arrays for each pooled state, in KDL's joint order (found by name).
struct KdlState {
  KDL::JntArray q, qd, qdd;
};

std::vector<KdlState> KdlPool(const RobotModel& model, const std::vector<std::string>& kdl_joint_names) {
  const std::vector<State> pool = StatePool(model);
  std::vector<KdlState> out(pool.size());
  const unsigned n = static_cast<unsigned>(kdl_joint_names.size());
  for (std::size_t s = 0; s < pool.size(); ++s) {
    out[s].q.resize(n);
    out[s].qd.resize(n);
    out[s].qdd.resize(n);
    for (unsigned j = 0; j < n; ++j) {
      const int i = model.joints()[model.GetJointIndex(kdl_joint_names[j])].q_index;
      out[s].q(j) = pool[s].q(i);
      out[s].qd(j) = pool[s].qd(i);
      out[s].qdd(j) = pool[s].qdd(i);
    }
  }
  return out;
}

std::vector<std::string> ChainJointNames(const KDL::Chain& chain) {
  std::vector<std::string> names;
  for (unsigned i = 0; i < chain.getNrOfSegments(); ++i) {
    const KDL::Joint& joint = chain.getSegment(i).getJoint();
    if (joint.getType() != KDL::Joint::None) names.push_back(joint.getName());
  }
  return names;
}

void BM_Kdl_ChainIdSolverRne_7dofArm(benchmark::State& state) {
  const KDL::Chain chain = ArmChain();
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, kGravity));
  const std::vector<KdlState> pool = KdlPool(ArmModel(), ChainJointNames(chain));
  const KDL::Wrenches no_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(chain.getNrOfJoints());
  std::size_t i = 0;
  for (auto _ : state) {
    const KdlState& s = pool[i++ % kPoolSize];
    solver.CartToJnt(s.q, s.qd, s.qdd, no_wrenches, tau);
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_Kdl_TreeIdSolverRne_9dof(benchmark::State& state) {
  const KDL::Tree& tree = Tree();
  KDL::TreeIdSolver_RNE solver(tree, KDL::Vector(0, 0, kGravity));
  std::vector<std::string> names(tree.getNrOfJoints());
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
    if (joint.getType() != KDL::Joint::None) names[GetTreeElementQNr(element)] = joint.getName();
  }
  const std::vector<KdlState> pool = KdlPool(FullModel(), names);
  const KDL::WrenchMap no_wrenches;
  KDL::JntArray tau(tree.getNrOfJoints());
  std::size_t i = 0;
  for (auto _ : state) {
    const KdlState& s = pool[i++ % kPoolSize];
    solver.CartToJnt(s.q, s.qd, s.qdd, no_wrenches, tau);
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_Kdl_ChainDynParamMass_7dofArm(benchmark::State& state) {
  const KDL::Chain chain = ArmChain();
  KDL::ChainDynParam solver(chain, KDL::Vector(0, 0, kGravity));
  const std::vector<KdlState> pool = KdlPool(ArmModel(), ChainJointNames(chain));
  KDL::JntSpaceInertiaMatrix M(chain.getNrOfJoints());
  std::size_t i = 0;
  for (auto _ : state) {
    solver.JntToMass(pool[i++ % kPoolSize].q, M);
    benchmark::DoNotOptimize(M.data.data());
  }
}

void BM_InverseDynamics_MassMatrix_7dofArm(benchmark::State& state) {
  InverseDynamics dynamics(ArmModel());
  const std::vector<State> pool = StatePool(ArmModel());
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::MatrixXd M = dynamics.MassMatrix(pool[i++ % kPoolSize].q);
    benchmark::DoNotOptimize(M.data());
  }
}

BENCHMARK(BM_Kdl_ChainIdSolverRne_7dofArm);
BENCHMARK(BM_Kdl_TreeIdSolverRne_9dof);
BENCHMARK(BM_InverseDynamics_MassMatrix_7dofArm);
BENCHMARK(BM_Kdl_ChainDynParamMass_7dofArm);

#endif  // RINGTOSS_BENCH_WITH_KDL

}  // namespace
}  // namespace ringtoss

BENCHMARK_MAIN();
