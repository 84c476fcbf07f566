#pragma once
// The scratch of the walks over a MultibodyModel (Pinocchio's Data): everything a walk writes.
// Each walk sizes what it writes on first use (Fit*), or the model constructor sizes it all at
// once; after that no walk allocates. One per thread or caller; what a walk leaves here is valid
// until the next walk that writes it. Per-body entries are indexed by BodyIndex::value.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <type_traits>
#include <vector>

#include "core/model/multibody_model.h"

namespace ringtoss {

struct MultibodyData {
  MultibodyData() = default;
  explicit MultibodyData(const MultibodyModel& model) {
    FitPoses(model);
    FitMotions(model);
    FitForces(model);
    FitComposites(model);
    path.reserve(model.num_bodies());
  }

  std::vector<Eigen::Isometry3d> X_PC;  // its frame in its parent's: the joint transform at q
  std::vector<Eigen::Isometry3d> X_WC;  // its frame in the world
  // Spatial velocity and acceleration in the body's own frame: ω and the origin's velocity v;
  // ω̇ and v̇ (the spatial acceleration: the origin's classical one is v̇ + ω × v).
  std::vector<Eigen::Vector3d> w, v, dw, dv;
  std::vector<Eigen::Vector3d> n, f;    // RNEA: force through the joint (moment about the origin, force)
  std::vector<BodyInertia> composite;   // CRBA: the body and everything it carries
  std::vector<BodyIndex> path;          // a path (MultibodyModel::PathTo) for single-body walks

  void FitPoses(const MultibodyModel& model) {
    Fit(X_PC, model, Eigen::Isometry3d::Identity());
    Fit(X_WC, model, Eigen::Isometry3d::Identity());
  }
  void FitMotions(const MultibodyModel& model) {
    for (auto* motion : {&w, &v, &dw, &dv}) Fit(*motion, model, Eigen::Vector3d::Zero());
  }
  void FitForces(const MultibodyModel& model) {
    Fit(n, model, Eigen::Vector3d::Zero());
    Fit(f, model, Eigen::Vector3d::Zero());
  }
  void FitComposites(const MultibodyModel& model) { Fit(composite, model, BodyInertia()); }

 private:
  template <class T>
  static void Fit(std::vector<T>& entries, const MultibodyModel& model, const std::type_identity_t<T>& value) {
    if (entries.size() != static_cast<std::size_t>(model.num_bodies())) entries.assign(model.num_bodies(), value);
  }
};

}  // namespace ringtoss
