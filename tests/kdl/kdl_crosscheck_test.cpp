// Forward kinematics and Jacobians of scenes/models/iiwa14_wsg50.urdf: core against KDL (loaded
// with kdl_parser) at random configurations inside the joint limits. KDL's Jacobian is [v; ω]
// of the chain tip, in the base frame: the same convention as ComputeGeometricJacobian with
// X_WB = identity.

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "core/model/robot_model.h"

namespace ringtoss {
namespace {

constexpr const char* kUrdfPath = RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf";
constexpr const char* kTips[] = {"iiwa_link_7", "iiwa_link_ee", "wsg_grasp_frame", "wsg_finger_left",
                                 "wsg_finger_right"};
constexpr int kConfigurations = 1000;
constexpr double kTolerance = 1e-12;  // measured: below 1e-15 (m, rad, Jacobian entries)

// A KDL chain from the root to one tip, with the index into our q of each of its joints.
struct TipChain {
  std::string tip;
  int link = -1;
  KDL::Chain chain;
  std::vector<int> q_index;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jacobian;
};

Eigen::Isometry3d ToEigen(const KDL::Frame& frame) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = frame.M(r, c);
    X.translation()(r) = frame.p(r);
  }
  return X;
}

double RotationAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

std::string Sci(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class KdlCrosscheckTest : public testing::Test {
 protected:
  void SetUp() override {
    model_ = std::make_unique<RobotModel>(RobotModel::FromUrdfFile(kUrdfPath));
    ASSERT_TRUE(kdl_parser::treeFromFile(kUrdfPath, tree_));
    const std::string root = model_->links()[model_->root_link()].name;
    for (const char* tip : kTips) {
      auto chain = std::make_unique<TipChain>();
      chain->tip = tip;
      chain->link = model_->GetLinkIndex(tip);
      ASSERT_TRUE(tree_.getChain(root, tip, chain->chain)) << tip;
      for (unsigned i = 0; i < chain->chain.getNrOfSegments(); ++i) {
        const KDL::Joint& joint = chain->chain.getSegment(i).getJoint();
        if (joint.getType() == KDL::Joint::None) continue;
        const int q_index = model_->joints()[model_->GetJointIndex(joint.getName())].q_index;
        ASSERT_GE(q_index, 0) << joint.getName();
        chain->q_index.push_back(q_index);
      }
      ASSERT_EQ(chain->q_index.size(), chain->chain.getNrOfJoints());
      chain->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain->chain);
      chain->jacobian = std::make_unique<KDL::ChainJntToJacSolver>(chain->chain);
      chains_.push_back(std::move(chain));
    }
  }

  Eigen::VectorXd RandomPositions(std::mt19937& rng) const {
    Eigen::VectorXd q(model_->num_positions());
    for (int i = 0; i < q.size(); ++i) {
      q(i) = std::uniform_real_distribution<double>(model_->lower_limits()(i), model_->upper_limits()(i))(rng);
    }
    return q;
  }

  static KDL::JntArray ChainPositions(const TipChain& chain, const Eigen::VectorXd& q) {
    KDL::JntArray q_chain(chain.chain.getNrOfJoints());
    for (std::size_t i = 0; i < chain.q_index.size(); ++i) q_chain(i) = q(chain.q_index[i]);
    return q_chain;
  }

  std::unique_ptr<RobotModel> model_;
  KDL::Tree tree_;
  std::vector<std::unique_ptr<TipChain>> chains_;
};

TEST_F(KdlCrosscheckTest, SameTree) {
  EXPECT_EQ(static_cast<int>(tree_.getNrOfJoints()), model_->num_positions());
  EXPECT_EQ(tree_.getNrOfSegments() + 1, model_->links().size());  // KDL's root is not a segment
  EXPECT_EQ(chains_[0]->chain.getNrOfJoints(), 7u);                // root .. iiwa_link_7
  EXPECT_EQ(chains_[3]->chain.getNrOfJoints(), 8u);                // .. wsg_finger_left
}

TEST_F(KdlCrosscheckTest, ForwardKinematicsAndJacobiansAgree) {
  std::mt19937 rng(20240613);
  double max_position_m = 0.0;
  double max_rotation_rad = 0.0;
  double max_jacobian_link_7 = 0.0;
  double max_jacobian_all = 0.0;
  for (int trial = 0; trial < kConfigurations; ++trial) {
    const Eigen::VectorXd q = RandomPositions(rng);
    const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(*model_, q);
    for (const auto& chain : chains_) {
      const KDL::JntArray q_chain = ChainPositions(*chain, q);
      KDL::Frame frame;
      ASSERT_GE(chain->fk->JntToCart(q_chain, frame), 0);
      const Eigen::Isometry3d X_kdl = ToEigen(frame);
      const Eigen::Isometry3d& X_ours = X_WL[chain->link];
      const double position = (X_ours.translation() - X_kdl.translation()).norm();
      const double rotation = RotationAngle(X_ours.linear() * X_kdl.linear().transpose());
      max_position_m = std::max(max_position_m, position);
      max_rotation_rad = std::max(max_rotation_rad, rotation);
      ASSERT_LT(position, kTolerance) << chain->tip << " trial " << trial;
      ASSERT_LT(rotation, kTolerance) << chain->tip << " trial " << trial;

      KDL::Jacobian J_kdl(chain->chain.getNrOfJoints());
      ASSERT_GE(chain->jacobian->JntToJac(q_chain, J_kdl), 0);
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J_ours = ComputeGeometricJacobian(*model_, q, chain->link);
      // Our columns on the chain equal KDL's; the others are zero.
      Eigen::Matrix<double, 6, Eigen::Dynamic> J_kdl_full = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, q.size());
      for (std::size_t i = 0; i < chain->q_index.size(); ++i) J_kdl_full.col(chain->q_index[i]) = J_kdl.data.col(i);
      const double jacobian = (J_ours - J_kdl_full).cwiseAbs().maxCoeff();
      max_jacobian_all = std::max(max_jacobian_all, jacobian);
      if (chain->tip == "iiwa_link_7") max_jacobian_link_7 = std::max(max_jacobian_link_7, jacobian);
      ASSERT_LT(jacobian, kTolerance) << chain->tip << " trial " << trial << "\n" << J_ours << "\n\n" << J_kdl_full;
    }
  }
  RecordProperty("max_position_deviation_m", Sci(max_position_m));
  RecordProperty("max_rotation_deviation_rad", Sci(max_rotation_rad));
  RecordProperty("max_jacobian_deviation_link_7", Sci(max_jacobian_link_7));
  RecordProperty("max_jacobian_deviation_all_tips", Sci(max_jacobian_all));
  std::cout << "KDL cross-check over " << kConfigurations << " configurations: max position deviation "
            << max_position_m << " m, max rotation deviation " << max_rotation_rad
            << " rad, max Jacobian deviation " << max_jacobian_link_7 << " (iiwa_link_7), " << max_jacobian_all
            << " (all tips)\n";
}

}  // namespace
}  // namespace ringtoss
