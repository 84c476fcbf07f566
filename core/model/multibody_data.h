#pragma once
// The scratch of the walks over a MultibodyModel (Pinocchio's Data): everything a walk writes.
// Each walk sizes what it writes on first use (Fit*), or the model constructor sizes it all at
// once; after that no walk allocates. One per thread or caller; what a walk leaves here is valid
// until the next walk that writes it. Per-body entries are indexed by BodyIndex::value.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/model/multibody_model.h"

namespace ringtoss {

// A body's spatial velocity and acceleration in its own frame: ω and the origin's velocity v; ω̇
// and v̇ (the spatial acceleration: the origin's classical one is v̇ + ω × v).
struct BodyMotion {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Eigen::Vector3d dw = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
};

// A spatial force in a body's frame: moment n about the origin, force f.
struct BodyForce {
  Eigen::Vector3d n = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
};

struct MultibodyData {
  MultibodyData() = default;
  explicit MultibodyData(const MultibodyModel& model) {
    FitJointTransforms(model);
    FitPoses(model);
    FitMotions(model);
    FitForces(model);
    FitComposites(model);
    path.reserve(model.num_bodies());
  }

  // Its frame in its parent's, the joint transform at q (rotation and translation kept apart: the
  // dynamics read them back as whole 3×3s, which an Isometry3d's 4×4 layout slows).
  std::vector<Eigen::Matrix3d> R_PC;
  std::vector<Eigen::Vector3d> p_PC;
  std::vector<Eigen::Isometry3d> X_WC;  // its frame in the world
  std::vector<BodyMotion> motion;
  std::vector<BodyForce> force;         // RNEA: the force its joint transmits
  std::vector<BodyInertia> composite;   // CRBA: the body and everything it carries
  std::vector<BodyIndex> path;          // a path (MultibodyModel::PathTo) for single-body walks

  void FitJointTransforms(const MultibodyModel& model) {
    Fit(R_PC, model);
    Fit(p_PC, model);
  }
  void FitPoses(const MultibodyModel& model) { Fit(X_WC, model); }
  void FitMotions(const MultibodyModel& model) { Fit(motion, model); }
  void FitForces(const MultibodyModel& model) { Fit(force, model); }
  void FitComposites(const MultibodyModel& model) { Fit(composite, model); }

 private:
  template <class T>
  static void Fit(std::vector<T>& entries, const MultibodyModel& model) {
    if (entries.size() != static_cast<std::size_t>(model.num_bodies())) entries.resize(model.num_bodies());
  }
};

}  // namespace ringtoss
