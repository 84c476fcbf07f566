// The JSON trajectory read back (follow FILE.json): what WriteTrajectoryJson writes returns as the
// same knots, gripper commands, phases and release instant; the plan's JSON export follows like
// its CSV; malformed files give one located error. Also the JSON reader underneath (core/text).

#include "core/trajectory/trajectory_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/scene/scene_loader.h"
#include "core/text/json.h"
#include "core/trajectory/trajectory_csv.h"
#include "tests/unit/trajectory_test_helpers.h"

namespace ringtoss {
namespace {

using test::Knot;
using test::Vec;

const RobotModel& Robot() {
  static const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  return loaded.robot;
}

std::string ErrorOf(const std::string& json) {
  try {
    ParseTrajectoryJson(json, "t.json", Robot());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryJsonTest, ReadsBackWhatIsWritten) {
  std::vector<TrajectoryKnot> knots = {Knot(0.0, Vec({0.0, 0.3}), Vec({0.0, 0.0}), Vec({0.0, 0.0})),
                                       Knot(0.7, Vec({0.4, 0.2}), Vec({0.5, -0.1}), Vec({0.0, 1.0})),
                                       Knot(1.5, Vec({0.5, 0.3}), Vec({0.0, 0.0}), Vec({0.0, 0.0}))};
  knots[0].phase = "out";
  knots[0].gripper_width_m = 0.1;
  knots[1].phase = "back";
  knots[1].gripper_width_m = 0.02;
  const JointTrajectory written(Robot(), {"iiwa_joint_1", "iiwa_joint_2"}, knots);
  const std::string json = FormatTrajectoryJson(written, 0.1, 0.9);
  const TrajectoryJson read = ParseTrajectoryJson(json, "t.json", Robot());
  EXPECT_EQ(read.trajectory.joint_names(), written.joint_names());
  ASSERT_TRUE(read.release_time_s);
  EXPECT_NEAR(*read.release_time_s, 0.9, 1e-12);
  EXPECT_EQ(read.trajectory.knots().size(), 16u);  // every 0.1 s and the knot at 0.7 s
  for (double t = 0.0; t <= 1.5; t += 0.05) {
    const JointSample a = written.Sample(t), b = read.trajectory.Sample(t);
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-5) << t;
    EXPECT_EQ(read.trajectory.PhaseAt(t), written.PhaseAt(t)) << t;
    EXPECT_EQ(read.trajectory.GripperWidthAt_m(t), written.GripperWidthAt_m(t)) << t;
  }
  // At the samples, exactly the written numbers.
  EXPECT_NEAR(read.trajectory.Sample(0.7).q(0), 0.4, 1e-12);
  EXPECT_NEAR(read.trajectory.Sample(0.7).qd(1), -0.1, 1e-12);
}

TEST(TrajectoryJsonTest, RosMessageAloneReadsToo) {
  // Positions only (no velocities, accelerations, gripper or release): a clamped spline.
  const TrajectoryJson read = ParseTrajectoryJson(
      R"({"joint_names": ["iiwa_joint_1"], "points": [
          {"positions": [0], "velocities": [], "accelerations": [], "time_from_start": {"sec": 0, "nanosec": 0}},
          {"positions": [0.5], "time_from_start": {"sec": 1, "nanosec": 500000000}}]})",
      "t.json", Robot());
  EXPECT_EQ(read.trajectory.interpolation(), TrajectoryInterpolation::kClampedCubicSpline);
  EXPECT_DOUBLE_EQ(read.trajectory.end_time_s(), 1.5);
  EXPECT_FALSE(read.release_time_s);
  EXPECT_FALSE(read.trajectory.has_gripper_commands());
}

TEST(TrajectoryJsonTest, ErrorsNameTheFileLineAndMember) {
  const std::string point0 = R"({"positions": [0], "time_from_start": {"sec": 0, "nanosec": 0}})";
  EXPECT_EQ(ErrorOf("{\"joint_names\": [\"elbow\"],\n \"points\": []}"),
            "t.json:1: elbow is not a joint of iiwa14_wsg50");
  EXPECT_EQ(ErrorOf(R"({"joint_names": ["iiwa_joint_ee"], "points": []})"),
            "t.json:1: iiwa_joint_ee is a fixed joint of iiwa14_wsg50");
  EXPECT_EQ(ErrorOf(R"({"joint_names": ["iiwa_joint_1"], "points": []})"), "t.json:1: the trajectory has no points");
  EXPECT_EQ(ErrorOf("{\"joint_names\": [\"iiwa_joint_1\"],\n\"points\": [\n" + point0 + ",\n" + point0 + "]}"),
            "t.json:4: points[1]: time_from_start must increase from point to point");
  EXPECT_EQ(
      ErrorOf(
          R"({"joint_names": ["iiwa_joint_1"], "points": [{"positions": [0, 1], "time_from_start": {"sec": 0, "nanosec": 0}}]})"),
      "t.json:1: points[0].positions has 2 entries, expected 1 (one per joint name)");
  EXPECT_EQ(
      ErrorOf(
          R"({"joint_names": ["iiwa_joint_1"], "points": [{"positions": [3.1], "time_from_start": {"sec": 0, "nanosec": 0}}]})"),
      "t.json:1: points[0]: iiwa_joint_1 position 3.1 is outside its limits [-2.967060, 2.967060]");
  EXPECT_EQ(
      ErrorOf(
          R"({"joint_names": ["iiwa_joint_1"], "points": [{"positions": [0], "time_from_start": {"sec": 0.5, "nanosec": 0}}]})"),
      "t.json:1: points[0].time_from_start: sec must be a whole number >= 0 and nanosec a whole number in [0, 1e9)");
  EXPECT_EQ(ErrorOf(R"({"joint_names": ["iiwa_joint_1"], "points": [)" + point0 +
                    R"(], "gripper": [{"width_m": 0.1, "time_from_start": {"sec": 0, "nanosec": 5}}]})"),
            "t.json:1: gripper[0]: no point has this time_from_start");
  EXPECT_EQ(ErrorOf(R"({"joint_names": ["iiwa_joint_1"]})"), "t.json: line 1: the object has no \"points\" member");
  EXPECT_EQ(ErrorOf(R"({"joint_names": "iiwa_joint_1", "points": []})"),
            "t.json: line 1: expected an array, got a string");
  EXPECT_EQ(ErrorOf("{\"joint_names\": [\n\"iiwa_joint_1\" \"x\"]}"), "t.json:2: expected ',' or ']' in an array");
}

TEST(JsonTest, ParsesValuesAndRejectsWhatIsNotJson) {
  const JsonValue v = ParseJson(R"( {"a": [1, -2.5e3, true, false, null], "s": "x\"\\\n\u00e9", "o": {}} )", "j");
  const auto& a = v.At("a").AsArray();
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].AsNumber(), 1.0);
  EXPECT_EQ(a[1].AsNumber(), -2500.0);
  EXPECT_TRUE(a[2].AsBool());
  EXPECT_FALSE(a[3].AsBool());
  EXPECT_TRUE(a[4].is_null());
  EXPECT_EQ(v.At("s").AsString(), "x\"\\\n\xC3\xA9");
  EXPECT_EQ(v.Find("nope"), nullptr);
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "01", "1.", "-", "nan", "1e999", "\"\t\"", "[1] 2", "tru"}) {
    EXPECT_THROW(ParseJson(bad, "j"), InputError) << bad;
  }
  EXPECT_THROW(ParseJson(std::string(100, '[') + std::string(100, ']'), "j"), InputError);  // too deep
}

}  // namespace
}  // namespace ringtoss
