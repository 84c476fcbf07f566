#include "shell/vector_args.h"

#include "core/math/pose.h"
#include "shell/format.h"

namespace ringtoss::shell {

std::vector<ArgSpec> PoseArgSpecs() {
  return {{.name = "X", .kind = ArgKind::kNumber},
          {.name = "Y", .kind = ArgKind::kNumber},
          {.name = "Z", .kind = ArgKind::kNumber},
          {.name = "ROLL", .kind = ArgKind::kNumber, .optional = true, .group = "rpy"},
          {.name = "PITCH", .kind = ArgKind::kNumber, .optional = true, .group = "rpy"},
          {.name = "YAW", .kind = ArgKind::kNumber, .optional = true, .group = "rpy"},
          {.name = "UNIT", .kind = ArgKind::kChoice, .optional = true, .choices = {"deg", "rad"}}};
}

Eigen::Isometry3d PoseFromArgs(const Args& args) {
  const Eigen::Vector3d p(args.number("X"), args.number("Y"), args.number("Z"));
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (args.has("ROLL")) rpy = Eigen::Vector3d(args.number("ROLL"), args.number("PITCH"), args.number("YAW"));
  if (args.has("UNIT") && args.word("UNIT") == "deg") rpy *= DegToRad(1.0);
  return MakePose(p, rpy);
}

std::vector<ArgSpec> TwistArgSpecs() {
  return {{.name = "VX", .kind = ArgKind::kNumber},
          {.name = "VY", .kind = ArgKind::kNumber},
          {.name = "VZ", .kind = ArgKind::kNumber},
          {.name = "WX", .kind = ArgKind::kNumber, .optional = true, .group = "w"},
          {.name = "WY", .kind = ArgKind::kNumber, .optional = true, .group = "w"},
          {.name = "WZ", .kind = ArgKind::kNumber, .optional = true, .group = "w"}};
}

Eigen::Vector3d LinearVelocityFromArgs(const Args& args) {
  return {args.number("VX"), args.number("VY"), args.number("VZ")};
}

Eigen::Vector3d AngularVelocityFromArgs(const Args& args) {
  if (!args.has("WX")) return Eigen::Vector3d::Zero();
  return {args.number("WX"), args.number("WY"), args.number("WZ")};
}

}  // namespace ringtoss::shell
