#pragma once
// Indices that carry what they index, so that a link index cannot be passed where an entry of q is
// meant: LinkIndex (RobotModel::links()), JointIndex (RobotModel::joints()), QIndex (an entry of
// q, q̇, τ) and BodyIndex (MultibodyModel's bodies). A default one is invalid (-1: "none", e.g.
// the fixed base as a parent).

#include <compare>

namespace ringtoss {

template <class Tag>
struct TypedIndex {
  int value = -1;

  constexpr TypedIndex() = default;
  constexpr explicit TypedIndex(int index) : value(index) {}
  constexpr bool valid() const { return value >= 0; }
  friend constexpr auto operator<=>(TypedIndex, TypedIndex) = default;
};

using LinkIndex = TypedIndex<struct LinkIndexTag>;
using JointIndex = TypedIndex<struct JointIndexTag>;
using QIndex = TypedIndex<struct QIndexTag>;
using BodyIndex = TypedIndex<struct BodyIndexTag>;

}  // namespace ringtoss
