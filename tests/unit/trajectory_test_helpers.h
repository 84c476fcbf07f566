#pragma once
// Small builders shared by the trajectory tests.

#include <Eigen/Core>
#include <initializer_list>
#include <utility>

#include "core/trajectory/joint_trajectory.h"

namespace ringtoss::test {

inline Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

inline TrajectoryKnot Knot(double t_s, Eigen::VectorXd q, Eigen::VectorXd qd = {}, Eigen::VectorXd qdd = {}) {
  TrajectoryKnot knot;
  knot.t_s = t_s;
  knot.q = std::move(q);
  knot.qd = std::move(qd);
  knot.qdd = std::move(qdd);
  return knot;
}

}  // namespace ringtoss::test
