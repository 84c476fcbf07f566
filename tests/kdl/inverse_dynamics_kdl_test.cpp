// Inverse dynamics and mass matrix of scenes/models/iiwa14_wsg50.urdf: core against KDL (loaded
// with kdl_parser) at random (q, q̇, q̈), gravity (0, 0, −9.81), base at the identity.
//
// Arm: KDL's ChainIdSolver_RNE and ChainDynParam on the chain iiwa_link_0 → wsg_grasp_frame carry
// the arm and the gripper body (merged through the fixed wsg_mount) but not the fingers, which
// branch off wsg_body. So our side of that comparison is a variant of the URDF with the two finger
// joints and links cut out (7 positions), rather than the fingers frozen (their 0.1 kg would count
// on our side only).
// Whole robot: KDL's TreeIdSolver_RNE on the full tree against our 9-position model.

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/arm_only_urdf.h"
#include "core/dynamics/inverse_dynamics.h"
#include "core/model/robot_model.h"

namespace ringtoss {
namespace {

using Eigen::VectorXd;

constexpr const char* kUrdfPath = RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf";
constexpr const char* kRoot = "iiwa_link_0";
constexpr const char* kTip = "wsg_grasp_frame";
constexpr int kSamples = 1000;
constexpr double kToleranceNm = 1e-12;  // measured: 6e-14 N·m on torques up to 166 N·m
constexpr double kGravity = -9.81;

using test::ArmOnlyUrdf;
using test::ReadFile;

std::string Sci(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class InverseDynamicsKdlTest : public testing::Test {
 protected:
  void SetUp() override {
    const std::string urdf = ReadFile(kUrdfPath);
    ASSERT_FALSE(urdf.empty());
    const std::string arm_urdf = ArmOnlyUrdf(urdf);
    ASSERT_FALSE(arm_urdf.empty());
    full_ = std::make_unique<RobotModel>(RobotModel::FromUrdfString(urdf, "iiwa14_wsg50.urdf"));
    arm_ = std::make_unique<RobotModel>(RobotModel::FromUrdfString(arm_urdf, "iiwa14_wsg50_arm_only.urdf"));
    ASSERT_EQ(full_->num_positions(), 9);
    ASSERT_EQ(arm_->num_positions(), 7);

    ASSERT_TRUE(kdl_parser::treeFromString(urdf, tree_));
    ASSERT_TRUE(tree_.getChain(kRoot, kTip, chain_));
    for (unsigned i = 0; i < chain_.getNrOfSegments(); ++i) {
      const KDL::Joint& joint = chain_.getSegment(i).getJoint();
      if (joint.getType() == KDL::Joint::None) continue;
      const int q_index = arm_->joints()[arm_->GetJointIndex(joint.getName())].q_index;
      ASSERT_GE(q_index, 0) << joint.getName();
      chain_q_index_.push_back(q_index);
    }
    ASSERT_EQ(chain_q_index_.size(), 7u);
    // Tree q numbers: KDL's own order, mapped by joint name.
    tree_q_index_.assign(tree_.getNrOfJoints(), -1);
    for (const auto& [name, element] : tree_.getSegments()) {
      const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
      if (joint.getType() == KDL::Joint::None) continue;
      tree_q_index_.at(GetTreeElementQNr(element)) = full_->joints()[full_->GetJointIndex(joint.getName())].q_index;
    }
    ASSERT_EQ(tree_q_index_.size(), 9u);
    ASSERT_EQ(std::count(tree_q_index_.begin(), tree_q_index_.end(), -1), 0);
  }

  // q inside the limits, q̇ inside the velocity limits, |q̈| < 10.
  void RandomState(const RobotModel& model, std::mt19937& rng, VectorXd* q, VectorXd* qd, VectorXd* qdd) const {
    const int n = model.num_positions();
    q->resize(n);
    qd->resize(n);
    qdd->resize(n);
    for (int i = 0; i < n; ++i) {
      (*q)(i) = std::uniform_real_distribution<double>(model.lower_limits()(i), model.upper_limits()(i))(rng);
      (*qd)(i) = std::uniform_real_distribution<double>(-model.velocity_limits()(i), model.velocity_limits()(i))(rng);
      (*qdd)(i) = std::uniform_real_distribution<double>(-10.0, 10.0)(rng);
    }
  }

  static KDL::JntArray Gather(const std::vector<int>& q_index, const VectorXd& x) {
    KDL::JntArray out(static_cast<unsigned>(q_index.size()));
    for (std::size_t i = 0; i < q_index.size(); ++i) out(i) = x(q_index[i]);
    return out;
  }

  std::unique_ptr<RobotModel> full_;
  std::unique_ptr<RobotModel> arm_;
  KDL::Tree tree_;
  KDL::Chain chain_;
  std::vector<int> chain_q_index_;  // chain joint -> arm_ q
  std::vector<int> tree_q_index_;   // KDL tree q_nr -> full_ q
};

TEST_F(InverseDynamicsKdlTest, ArmTorquesMatchChainRne) {
  InverseDynamics dynamics(*arm_);
  KDL::ChainIdSolver_RNE kdl(chain_, KDL::Vector(0, 0, kGravity));
  const KDL::Wrenches no_wrenches(chain_.getNrOfSegments(), KDL::Wrench::Zero());
  std::mt19937 rng(20240614);
  double max_dev_Nm = 0.0;
  double max_tau_Nm = 0.0;
  VectorXd q, qd, qdd;
  for (int trial = 0; trial < kSamples; ++trial) {
    RandomState(*arm_, rng, &q, &qd, &qdd);
    const VectorXd& tau_Nm = dynamics.Compute(q, qd, qdd, Eigen::Vector3d(0, 0, kGravity));
    KDL::JntArray tau_kdl(7);
    ASSERT_GE(kdl.CartToJnt(Gather(chain_q_index_, q), Gather(chain_q_index_, qd), Gather(chain_q_index_, qdd),
                            no_wrenches, tau_kdl),
              0);
    for (int i = 0; i < 7; ++i) {
      const double dev = std::abs(tau_Nm(chain_q_index_[i]) - tau_kdl(i));
      max_dev_Nm = std::max(max_dev_Nm, dev);
      max_tau_Nm = std::max(max_tau_Nm, std::abs(tau_kdl(i)));
      ASSERT_LT(dev, kToleranceNm) << "trial " << trial << " joint " << i;
    }
  }
  RecordProperty("max_torque_deviation_Nm", Sci(max_dev_Nm));
  std::cout << "ChainIdSolver_RNE over " << kSamples << " samples: max |dtau| " << max_dev_Nm
            << " N·m (max |tau| " << max_tau_Nm << " N·m)\n";
}

TEST_F(InverseDynamicsKdlTest, ArmMassMatrixMatchesChainDynParam) {
  InverseDynamics dynamics(*arm_);
  KDL::ChainDynParam kdl(chain_, KDL::Vector(0, 0, kGravity));
  std::mt19937 rng(20240615);
  double max_dev = 0.0;
  VectorXd q, qd, qdd;
  for (int trial = 0; trial < kSamples; ++trial) {
    RandomState(*arm_, rng, &q, &qd, &qdd);
    const Eigen::MatrixXd M = dynamics.MassMatrix(q);
    KDL::JntSpaceInertiaMatrix M_kdl(7);
    ASSERT_GE(kdl.JntToMass(Gather(chain_q_index_, q), M_kdl), 0);
    for (int r = 0; r < 7; ++r) {
      for (int c = 0; c < 7; ++c) {
        const double dev = std::abs(M(chain_q_index_[r], chain_q_index_[c]) - M_kdl(r, c));
        max_dev = std::max(max_dev, dev);
        ASSERT_LT(dev, kToleranceNm) << "trial " << trial << " (" << r << ", " << c << ")";
      }
    }
  }
  RecordProperty("max_mass_matrix_deviation", Sci(max_dev));
  std::cout << "ChainDynParam::JntToMass over " << kSamples << " samples: max |dM| " << max_dev << "\n";
}

TEST_F(InverseDynamicsKdlTest, WholeRobotTorquesMatchTreeRne) {
  InverseDynamics dynamics(*full_);
  KDL::TreeIdSolver_RNE kdl(tree_, KDL::Vector(0, 0, kGravity));
  const KDL::WrenchMap no_wrenches;
  std::mt19937 rng(20240616);
  double max_dev = 0.0;
  VectorXd q, qd, qdd;
  for (int trial = 0; trial < kSamples; ++trial) {
    RandomState(*full_, rng, &q, &qd, &qdd);
    const VectorXd& tau = dynamics.Compute(q, qd, qdd, Eigen::Vector3d(0, 0, kGravity));
    KDL::JntArray tau_kdl(9);
    ASSERT_GE(kdl.CartToJnt(Gather(tree_q_index_, q), Gather(tree_q_index_, qd), Gather(tree_q_index_, qdd),
                            no_wrenches, tau_kdl),
              0);
    for (int i = 0; i < 9; ++i) {
      const double dev = std::abs(tau(tree_q_index_[i]) - tau_kdl(i));
      max_dev = std::max(max_dev, dev);
      ASSERT_LT(dev, kToleranceNm) << "trial " << trial << " KDL joint " << i;
    }
  }
  RecordProperty("max_tree_torque_deviation", Sci(max_dev));
  std::cout << "TreeIdSolver_RNE over " << kSamples << " samples: max |dtau| " << max_dev << " (N·m, N)\n";
}

}  // namespace
}  // namespace ringtoss
