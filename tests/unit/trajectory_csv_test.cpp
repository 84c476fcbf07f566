// Trajectory CSV and JSON: write -> read round trips (same samples to 1e-9), the exact bytes of a
// small file worked out by hand, JSON shape and escaping, every reader error at its line and
// column (files in a temp dir), and the example trajectories in tests/golden/include/.

#include "tests/unit/trajectory_test_helpers.h"
#include "core/trajectory/trajectory_csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/model/robot_model.h"
#include "core/scene/scene_loader.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;
using Eigen::VectorXd;

const fs::path kSourceDir = RINGTOSS_SOURCE_DIR;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

const LoadedScene& DefaultScene() {
  static const LoadedScene loaded = LoadSceneFile(kSourceDir / "scenes" / "ring_toss.yaml");
  return loaded;
}
const RobotModel& Robot() { return DefaultScene().robot; }

using test::Knot;
using test::Vec;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh folder per test under the system temp dir, removed afterwards.
class TrajectoryCsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("ringtoss_traj_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Reads `text` from a file, expecting an InputError at FILE:line (line 0: at FILE alone) whose
  // message holds every one of `parts`.
  void ExpectError(const std::string& text, int line, const std::vector<std::string>& parts) {
    SCOPED_TRACE(text);
    const fs::path path = Write("case" + std::to_string(case_++) + ".csv", text);
    try {
      ReadTrajectoryCsv(path, Robot());
      ADD_FAILURE() << "no error; expected one at line " << line;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), line == 0 ? path.string() : path.string() + ":" + std::to_string(line)) << e.what();
      EXPECT_EQ(std::string(e.what()), e.where() + ": " + e.message());
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      for (const std::string& part : parts) {
        EXPECT_NE(e.message().find(part), std::string::npos) << "missing \"" << part << "\" in: " << e.what();
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "wrong exception type: " << e.what();
    }
  }

  fs::path dir_;
  int case_ = 0;
};

// --- Round trips ---------------------------------------------------------------------------------

// Two arm joints and a finger over 1.2 s, carrying derivatives up to `order`, with phases and
// gripper commands on some knots; the second knot is off the 10 ms grid.
JointTrajectory Example(int order) {
  const std::vector<double> times = {0.1, 0.4537, 0.8, 1.3};
  std::vector<TrajectoryKnot> knots;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    const bool end = k == 0 || k + 1 == times.size();
    const VectorXd q = Vec({0.3 * std::sin(2 * t), -0.5 + 0.2 * t, 0.02 + 0.02 * t});
    const VectorXd qd = end ? VectorXd::Zero(3) : Vec({0.6 * std::cos(2 * t), 0.2, 0.02});
    const VectorXd qdd = Vec({-1.2 * std::sin(2 * t), 0.1, 0.0});
    knots.push_back(Knot(t, q, order >= 1 ? qd : VectorXd(), order >= 2 ? qdd : VectorXd()));
  }
  knots[0].phase = "pregrasp";
  knots[0].gripper_width_m = 0.11;
  knots[2].phase = "grasp";
  knots[2].gripper_width_m = 0.062;
  return JointTrajectory(Robot(), {"iiwa_joint_2", "iiwa_joint_4", "wsg_finger_left_joint"}, knots);
}

class RoundTripTest : public TrajectoryCsvTest, public ::testing::WithParamInterface<int> {};

TEST_P(RoundTripTest, WriteThenReadGivesTheSameSamples) {
  const JointTrajectory original = Example(GetParam());
  const fs::path path = dir_ / "round_trip.csv";
  WriteTrajectoryCsv(path, original, "ring_toss", 0.01);
  const JointTrajectory read = ReadTrajectoryCsv(path, Robot());

  EXPECT_EQ(read.joint_names(), original.joint_names());
  EXPECT_EQ(read.interpolation(), TrajectoryInterpolation::kQuinticHermite);
  EXPECT_EQ(read.start_time_s(), original.start_time_s());
  EXPECT_EQ(read.end_time_s(), original.end_time_s());
  // 0.1 .. 1.3 s every 10 ms (121 grid times, the ends being knots) plus the off-grid knot.
  ASSERT_EQ(read.knots().size(), 122u);
  for (const TrajectoryKnot& knot : read.knots()) {
    SCOPED_TRACE("t = " + std::to_string(knot.t_s));
    const JointSample a = original.Sample(knot.t_s), b = read.Sample(knot.t_s);
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.qd - b.qd).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.qdd - b.qdd).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(read.PhaseAt(knot.t_s), original.PhaseAt(knot.t_s));
    const double width_a = original.GripperWidthAt_m(knot.t_s), width_b = read.GripperWidthAt_m(knot.t_s);
    EXPECT_TRUE(std::isnan(width_a) ? std::isnan(width_b) : width_a == width_b);
  }
  // Between the written samples the quintic through them stays within 1e-6 of a C² original. A
  // cubic Hermite original's acceleration jumps by Δ at a knot and the row there carries the
  // right-hand value, so the sample interval ending at the knot bends by up to
  // max (s³ (1 − s)² / 2) Δ period² = 0.01728 Δ period² (the quintic's end-acceleration basis).
  double jump = 0.0;  // at interior knots (the holds' zero acceleration is outside the samples)
  for (std::size_t k = 1; k + 1 < original.knots().size(); ++k) {
    const double t = original.knots()[k].t_s;
    jump = std::max(jump, (original.Sample(t - 1e-9).qdd - original.Sample(t + 1e-9).qdd).cwiseAbs().maxCoeff());
  }
  if (original.interpolation() != TrajectoryInterpolation::kCubicHermite) {
    EXPECT_LT(jump, 1e-5);
  }
  const double tolerance = 1e-6 + 0.01728 * jump * 0.01 * 0.01;
  for (double t = 0.1; t < 1.3; t += 0.0033) {
    EXPECT_LT((original.Sample(t).q - read.Sample(t).q).cwiseAbs().maxCoeff(), tolerance) << t;
  }
  // The off-grid knot is a row of its own, carrying no annotations (it had none).
  bool found = false;
  for (const TrajectoryKnot& knot : read.knots()) found |= std::abs(knot.t_s - 0.4537) < 1e-12;
  EXPECT_TRUE(found);
  // Writing the re-read trajectory at the same period gives the same rows (a fixed point).
  const std::string first = ReadFile(path), second = FormatTrajectoryCsv(read, "ring_toss", 0.01);
  EXPECT_EQ(second.substr(second.find("\ntime_s,")), first.substr(first.find("\ntime_s,")));
}

INSTANTIATE_TEST_SUITE_P(Orders, RoundTripTest, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == 0 ? "Positions" : info.param == 1 ? "Velocities"
                                                                                              : "Accelerations");
                         });

// --- Exact output ----------------------------------------------------------------------------------

// iiwa_joint_1 from 0 to 0.5 rad in 1 s from q only: q = 0.5 (3 t² − 2 t³), qd = 3 t − 3 t²,
// qdd = 3 − 6 t, so at t = 0, 0.5, 1: q 0, 0.25, 0.5; qd 0, 0.75, 0; qdd 3, 0, −3.
JointTrajectory Tiny() {
  std::vector<TrajectoryKnot> knots = {Knot(0.0, Vec({0.0})), Knot(1.0, Vec({0.5}))};
  knots[0].phase = "out";
  knots[0].gripper_width_m = 0.1;
  return JointTrajectory(Robot(), {"iiwa_joint_1"}, knots);
}

TEST_F(TrajectoryCsvTest, WritesTheExpectedBytes) {
  const std::string expected =
      "# ringtoss joint trajectory (format: docs/trajectory-csv.md)\n"
      "# scene: ring_toss\n"
      "# knots: 2, clamped cubic spline; sampled every 0.5 s and at every knot\n"
      "# units: time_s s, *_pos rad or m, *_vel rad/s or m/s, *_acc rad/s^2 or m/s^2, gripper_width_m m\n"
      "time_s,phase,iiwa_joint_1_pos,iiwa_joint_1_vel,iiwa_joint_1_acc,gripper_width_m\n"
      "0.000000000,out,0.000000000,0.000000000,3.000000000,0.100000000\n"
      "0.500000000,,0.250000000,0.750000000,0.000000000,\n"
      "1.000000000,,0.500000000,0.000000000,-3.000000000,\n";
  EXPECT_EQ(FormatTrajectoryCsv(Tiny(), "ring_toss", 0.5), expected);
  const fs::path path = dir_ / "tiny.csv";
  WriteTrajectoryCsv(path, Tiny(), "ring_toss", 0.5);
  EXPECT_EQ(ReadFile(path), expected);
  WriteTrajectoryCsv(path, Tiny(), "ring_toss", 0.5);  // overwrites, same bytes
  EXPECT_EQ(ReadFile(path), expected);
  // Without a scene name, no scene line; without annotations, no phase or gripper column.
  const JointTrajectory plain(Robot(), {"iiwa_joint_1"}, {Knot(0.0, Vec({0.0})), Knot(1.0, Vec({0.5}))});
  const std::string text = FormatTrajectoryCsv(plain, "", 0.5);
  EXPECT_EQ(text.find("# scene"), std::string::npos);
  EXPECT_NE(text.find("\ntime_s,iiwa_joint_1_pos,iiwa_joint_1_vel,iiwa_joint_1_acc\n"), std::string::npos) << text;
}

TEST_F(TrajectoryCsvTest, WritesRosShapedJson) {
  const std::string expected =
      "{\n"
      "  \"joint_names\": [\"iiwa_joint_1\"],\n"
      "  \"points\": [\n"
      "    {\"positions\": [0.000000000], \"velocities\": [0.000000000], \"accelerations\": [3.000000000], "
      "\"time_from_start\": {\"sec\": 0, \"nanosec\": 0}},\n"
      "    {\"positions\": [0.250000000], \"velocities\": [0.750000000], \"accelerations\": [0.000000000], "
      "\"time_from_start\": {\"sec\": 0, \"nanosec\": 500000000}},\n"
      "    {\"positions\": [0.500000000], \"velocities\": [0.000000000], \"accelerations\": [-3.000000000], "
      "\"time_from_start\": {\"sec\": 1, \"nanosec\": 0}}\n"
      "  ],\n"
      "  \"gripper\": [\n"
      "    {\"width_m\": 0.100000000, \"time_from_start\": {\"sec\": 0, \"nanosec\": 0}}\n"
      "  ],\n"
      "  \"phases\": [\n"
      "    {\"phase\": \"out\", \"time_from_start\": {\"sec\": 0, \"nanosec\": 0}}\n"
      "  ]\n"
      "}\n";
  EXPECT_EQ(FormatTrajectoryJson(Tiny(), 0.5), expected);
  // The release instant, when given, after them.
  const std::string with_release = FormatTrajectoryJson(Tiny(), 0.5, 0.75);
  EXPECT_EQ(with_release.substr(with_release.size() - 58),
            "  ],\n  \"release_time\": {\"sec\": 0, \"nanosec\": 750000000}\n}\n");
  const fs::path path = dir_ / "tiny.json";
  WriteTrajectoryJson(path, Tiny(), 0.5);
  EXPECT_EQ(ReadFile(path), expected);

  // time_from_start counts from the first knot: -0.25 s -> 0, 1.5 s -> 1.75 s.
  const JointTrajectory shifted(Robot(), {"iiwa_joint_1"},
                                {Knot(-0.25, Vec({0.0})), Knot(1.5, Vec({0.0})), Knot(1.5 + 1e-9, Vec({0.0}))});
  const std::string json = FormatTrajectoryJson(shifted, 10.0);
  EXPECT_NE(json.find("{\"sec\": 0, \"nanosec\": 0}}"), std::string::npos) << json;
  EXPECT_NE(json.find("{\"sec\": 1, \"nanosec\": 750000000}"), std::string::npos) << json;
  EXPECT_NE(json.find("{\"sec\": 1, \"nanosec\": 750000001}"), std::string::npos) << json;
}

TEST_F(TrajectoryCsvTest, JsonEscapesJointNames) {
  // A joint named  q"u\o-é  (the quote as an XML entity in the URDF; UTF-8 passes through).
  const std::string urdf =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"q&quot;u\\o-\xC3\xA9\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint></robot>";
  const RobotModel robot = RobotModel::FromUrdfString(urdf, "escape.urdf");
  const std::string name = "q\"u\\o-\xC3\xA9";
  ASSERT_EQ(robot.position_names(), std::vector<std::string>{name});
  const JointTrajectory trajectory(robot, {name}, {Knot(0.0, Vec({0.0}))});
  const std::string json = FormatTrajectoryJson(trajectory, 0.1);
  EXPECT_NE(json.find("\"joint_names\": [\"q\\\"u\\\\o-\xC3\xA9\"]"), std::string::npos) << json;
}

TEST_F(TrajectoryCsvTest, WriterRejectsBadArguments) {
  EXPECT_THROW(FormatTrajectoryCsv(Tiny(), "x", 0.0), InputError);
  EXPECT_THROW(FormatTrajectoryCsv(Tiny(), "x", 1e-7), InputError);
  EXPECT_THROW(FormatTrajectoryCsv(Tiny(), "x", kNaN), InputError);
  EXPECT_THROW(FormatTrajectoryCsv(Tiny(), "two\nlines", 0.1), InputError);
  EXPECT_THROW(FormatTrajectoryJson(Tiny(), -1.0), InputError);
  try {
    WriteTrajectoryCsv(dir_ / "no_such_dir" / "x.csv", Tiny(), "x", 0.1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir_ / "no_such_dir" / "x.csv").string());
    EXPECT_NE(e.message().find("cannot write"), std::string::npos) << e.what();
  }
  // Knots closer than the written 1e-9 s cannot be told apart in the file.
  const JointTrajectory close(Robot(), {"iiwa_joint_1"}, {Knot(0.0, Vec({0.0})), Knot(1e-10, Vec({0.0}))});
  EXPECT_THROW(FormatTrajectoryCsv(close, "x", 0.1), InputError);
}

// --- Reader: accepted variants ----------------------------------------------------------------------

TEST_F(TrajectoryCsvTest, ReaderAcceptsCommentsBlankLinesCrlfSpacesAndPlainDecimals) {
  const fs::path path = Write("ok.csv",
                              "\xEF\xBB\xBF# a comment\r\n"
                              "\r\n"
                              "  # indented comment\r\n"
                              " time_s , iiwa_joint_3_pos ,gripper_width_m, phase\r\n"
                              "0, +0.5, , start\r\n"
                              "# between rows\r\n"
                              "\r\n"
                              ".5,-.25,1e-2,\r\n"
                              "1.0E0,2.5e-1,0.11,end");  // no final newline
  const JointTrajectory trajectory = ReadTrajectoryCsv(path, Robot());
  ASSERT_EQ(trajectory.knots().size(), 3u);
  EXPECT_EQ(trajectory.joint_names(), std::vector<std::string>{"iiwa_joint_3"});
  EXPECT_EQ(trajectory.interpolation(), TrajectoryInterpolation::kClampedCubicSpline);
  EXPECT_EQ(trajectory.knots()[0].q(0), 0.5);
  EXPECT_EQ(trajectory.knots()[1].t_s, 0.5);
  EXPECT_EQ(trajectory.knots()[1].q(0), -0.25);
  EXPECT_EQ(trajectory.knots()[2].q(0), 0.25);
  EXPECT_TRUE(std::isnan(trajectory.knots()[0].gripper_width_m));
  EXPECT_EQ(trajectory.knots()[1].gripper_width_m, 0.01);
  EXPECT_EQ(trajectory.knots()[0].phase, "start");
  EXPECT_EQ(trajectory.knots()[1].phase, "");
  EXPECT_EQ(trajectory.knots()[2].phase, "end");
}

TEST_F(TrajectoryCsvTest, ReaderOrdersJointsAsTheHeaderDoes) {
  const JointTrajectory trajectory = ReadTrajectoryCsv(
      Write("order.csv",
            "time_s,iiwa_joint_5_pos,iiwa_joint_2_pos,iiwa_joint_5_vel,iiwa_joint_2_vel\n"
            "0,0.1,0.2,0,0\n"
            "1,0.1,0.2,0,0\n"),
      Robot());
  EXPECT_EQ(trajectory.joint_names(), (std::vector<std::string>{"iiwa_joint_5", "iiwa_joint_2"}));
  EXPECT_EQ(trajectory.knots()[0].q, Vec({0.1, 0.2}));
  EXPECT_EQ(trajectory.interpolation(), TrajectoryInterpolation::kCubicHermite);
}

// --- Reader: errors ------------------------------------------------------------------------------

// Columns are checked in order, each once: the first unknown one is named even when a duplicate
// follows far later (a quadratic duplicate check ran first, 42 s for 100k columns, and named the
// duplicate).
TEST_F(TrajectoryCsvTest, ReaderRejectsTheFirstBadColumnAtOnce) {
  std::string header = "time_s,iiwa_joint_1_pos,bogus_0";
  for (int i = 1; i < 100'000; ++i) header += ",bogus_" + std::to_string(i);
  header += ",iiwa_joint_1_pos\n";
  ExpectError(header, 1, {"column 3 (bogus_0)", "unknown column"});
}

// Text from the file reaches the message without terminal escapes and at most ~80 bytes of it.
TEST_F(TrajectoryCsvTest, ReaderErrorsQuoteFileTextSafely) {
  ExpectError("time_s,\033]0;PWNED\007\n", 1, {"column 2 (?]0;PWNED?)", "unknown column"});
  const std::string huge(10'000'000, 'x');
  const fs::path path = Write("huge.csv", "time_s,iiwa_joint_1_pos," + huge + "\n");
  try {
    ReadTrajectoryCsv(path, Robot());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
    EXPECT_NE(std::string(e.what()).find("(10000000 bytes)"), std::string::npos) << e.what();
  }
  try {
    ReadTrajectoryCsv(Write("cell.csv", "time_s,iiwa_joint_1_pos\n0,\033[2J" + huge + "\n"), Robot());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
    EXPECT_EQ(std::string(e.what()).find('\033'), std::string::npos) << e.what();
  }
}

TEST_F(TrajectoryCsvTest, ReaderErrorsNameFileLineAndColumn) {
  const std::string j1 = "time_s,iiwa_joint_1_pos\n";
  // Empty or comments only: no line to point at.
  ExpectError("", 0, {"empty"});
  ExpectError("# only\n\n# comments\n", 0, {"empty", "no header"});
  // Header.
  ExpectError("iiwa_joint_1_pos\n0\n", 1, {"column 1 (iiwa_joint_1_pos)", "first column must be time_s",
                                           "no time_s column"});
  ExpectError("# c\niiwa_joint_1_pos,time_s\n", 2, {"column 1 (iiwa_joint_1_pos)", "time_s is column 2"});
  ExpectError("# c\ntime_s,elbow_pos\n0,0\n", 2, {"column 2 (elbow_pos)", "elbow is not a joint of iiwa14_wsg50",
                                                  "movable joints: iiwa_joint_1, "});
  ExpectError("time_s,iiwa_joint_ee_pos\n", 1, {"column 2 (iiwa_joint_ee_pos)", "iiwa_joint_ee is a fixed joint"});
  ExpectError("time_s,iiwa_joint_1_pos,foo\n", 1, {"column 3 (foo)", "unknown column"});
  ExpectError("time_s,iiwa_joint_1_pos,iiwa_joint_1_pos\n", 1, {"column 3 (iiwa_joint_1_pos)",
                                                                "duplicate column (also column 2)"});
  ExpectError("time_s,phase,iiwa_joint_1_pos,phase\n", 1, {"column 4 (phase)", "duplicate column (also column 2)"});
  ExpectError("time_s,,iiwa_joint_1_pos\n", 1, {"column 2 of the header is empty"});
  ExpectError("time_s,phase\n0,a\n", 1, {"names no joint"});
  ExpectError("time_s,iiwa_joint_1_pos,iiwa_joint_2_vel\n", 1, {"column 3 (iiwa_joint_2_vel)",
                                                                "no iiwa_joint_2_pos column"});
  ExpectError("time_s,iiwa_joint_1_pos,iiwa_joint_1_acc\n", 1, {"column 3 (iiwa_joint_1_acc)",
                                                                "no iiwa_joint_1_vel column"});
  ExpectError("time_s,iiwa_joint_1_pos,iiwa_joint_1_vel,iiwa_joint_2_pos\n", 1,
              {"same columns", "iiwa_joint_1 has _pos, _vel but iiwa_joint_2 has _pos"});
  ExpectError("# c\n" + j1, 2, {"header but no data rows"});
  // Rows.
  ExpectError(j1 + "0,0\n1,0,5\n", 3, {"expected 2 columns as in the header (line 1), got 3"});
  ExpectError(j1 + "0\n", 2, {"expected 2 columns", "got 1"});
  ExpectError(j1 + "0,abc\n", 2, {"column 2 (iiwa_joint_1_pos)", "expected a number, got \"abc\""});
  ExpectError(j1 + "0,0x10\n", 2, {"column 2 (iiwa_joint_1_pos)", "expected a number, got \"0x10\""});
  ExpectError(j1 + "0,1_000\n", 2, {"expected a number"});
  ExpectError(j1 + "zero,0\n", 2, {"column 1 (time_s)", "expected a number, got \"zero\""});
  ExpectError(j1 + "0,\n", 2, {"column 2 (iiwa_joint_1_pos)", "empty cell"});
  ExpectError(j1 + "0,nan\n", 2, {"column 2 (iiwa_joint_1_pos)", "must be a finite number, got nan"});
  ExpectError(j1 + "0,-NaN\n", 2, {"must be a finite number, got -NaN"});
  ExpectError(j1 + "inf,0\n", 2, {"column 1 (time_s)", "must be a finite number, got inf"});
  ExpectError(j1 + "0,-Infinity\n", 2, {"finite"});
  ExpectError(j1 + "0,1e999\n", 2, {"column 2", "within the range of a double, got 1e999"});
  ExpectError(j1 + "0,0\n0.5,0\n0.5,0\n", 4, {"column 1 (time_s)", "0.5 is not after the previous row's 0.5 (line 3)",
                                              "strictly increase"});
  ExpectError(j1 + "0,0\n# c\n\n-1,0\n", 5, {"column 1 (time_s)", "-1 is not after the previous row's 0 (line 2)"});
  ExpectError(j1 + "0,0\n1,3.1\n", 3, {"column 2 (iiwa_joint_1_pos)", "3.1 rad (177.62 deg) is outside iiwa_joint_1's "
                                       "limits [-2.967060, 2.967060] rad (-170.00 to 170.00 deg)"});
  ExpectError("time_s,wsg_finger_left_joint_pos\n0,0.06\n", 2,
              {"column 2 (wsg_finger_left_joint_pos)", "0.06 m is outside wsg_finger_left_joint's limits "
                                                       "[0.000000, 0.055000] m"});
  ExpectError("time_s,phase,iiwa_joint_1_pos\n0,lift off,0\n", 2, {"column 2 (phase)", "\"lift off\""});
  ExpectError("time_s,iiwa_joint_1_pos,gripper_width_m\n0,0,-0.01\n", 2, {"column 3 (gripper_width_m)", ">= 0"});
  ExpectError("time_s,iiwa_joint_1_pos,gripper_width_m\n0,0,nan\n", 2, {"column 3 (gripper_width_m)", "finite"});
  // CRLF and comments do not shift line numbers.
  ExpectError("# a\r\n# b\r\n" + std::string("time_s,iiwa_joint_1_pos\r\n0,0\r\n\r\n1,x\r\n"), 6, {"\"x\""});
}

TEST_F(TrajectoryCsvTest, MissingFileIsAnInputErrorAtTheFile) {
  const fs::path path = dir_ / "missing.csv";
  try {
    ReadTrajectoryCsv(path, Robot());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path.string());
    EXPECT_NE(e.message().find("cannot open trajectory file"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryCsvParseTest, ParseNamesTheSource) {
  try {
    ParseTrajectoryCsv("time_s,iiwa_joint_1_pos\n0,x\n", "inline.csv", Robot());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "inline.csv:2");
  }
}

// --- Example trajectories --------------------------------------------------------------------------

// The default scene's start pose, in trajectory order (the seven arm joints).
VectorXd InitialArmPose() {
  VectorXd q = VectorXd::Zero(7);
  for (int j = 0; j < 7; ++j) {
    const auto& positions = DefaultScene().scene.robot.initial_positions;
    const auto it = positions.find("iiwa_joint_" + std::to_string(j + 1));
    if (it != positions.end()) q(j) = it->second;
  }
  return q;
}

const std::vector<std::string> kArmJoints = {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3", "iiwa_joint_4",
                                             "iiwa_joint_5", "iiwa_joint_6", "iiwa_joint_7"};

TEST(ExampleTrajectoriesTest, HoldKeepsTheDefaultPoseForOneSecond) {
  const JointTrajectory hold = ReadTrajectoryCsv(kSourceDir / "tests/golden/include/traj_hold.csv", Robot());
  EXPECT_EQ(hold.joint_names(), kArmJoints);
  ASSERT_EQ(hold.knots().size(), 2u);
  EXPECT_EQ(hold.start_time_s(), 0.0);
  EXPECT_EQ(hold.duration_s(), 1.0);
  const VectorXd q0 = InitialArmPose();
  EXPECT_EQ(q0(3), -kPi / 2);
  EXPECT_EQ(q0(5), kPi / 2);
  for (double t : {0.0, 0.3, 1.0}) {
    const JointSample s = hold.Sample(t);
    EXPECT_EQ(s.q, q0) << t;
    EXPECT_EQ(s.qd, VectorXd::Zero(7)) << t;
    EXPECT_EQ(s.qdd, VectorXd::Zero(7)) << t;
  }
  EXPECT_FALSE(hold.CheckLimits(Robot()).has_value());
}

TEST(ExampleTrajectoriesTest, WaveSwingsJointOneOutAndBackWithinLimits) {
  const JointTrajectory wave = ReadTrajectoryCsv(kSourceDir / "tests/golden/include/traj_wave.csv", Robot());
  EXPECT_EQ(wave.joint_names(), kArmJoints);
  EXPECT_EQ(wave.duration_s(), 3.0);
  const std::optional<LimitViolation> violation = wave.CheckLimits(Robot());
  EXPECT_FALSE(violation.has_value()) << DescribeLimitViolation(*violation, Robot());
  // Symmetric knots give the spline zero velocity at the top, so each half is 0.5 (3 s² − 2 s³)
  // over 1.5 s: peak velocity 1.5 · 0.5 / 1.5 = 0.5 rad/s, peak acceleration 6 · 0.5 / 1.5² = 1.33.
  const VectorXd q0 = InitialArmPose();
  double max_velocity = 0.0, max_acceleration = 0.0;
  for (int i = 0; i <= 3000; ++i) {
    const double t = i * 1e-3;
    const JointSample s = wave.Sample(t);
    const double x = t <= 1.5 ? t / 1.5 : 2.0 - t / 1.5;
    EXPECT_NEAR(s.q(0), 0.5 * (3 * x * x - 2 * x * x * x), 1e-12) << t;
    EXPECT_EQ(s.q.tail(6), q0.tail(6)) << t;
    max_velocity = std::max(max_velocity, std::abs(s.qd(0)));
    max_acceleration = std::max(max_acceleration, std::abs(s.qdd(0)));
  }
  EXPECT_NEAR(max_velocity, 0.5, 1e-9);
  EXPECT_NEAR(max_acceleration, 6 * 0.5 / (1.5 * 1.5), 1e-9);
  EXPECT_LT((wave.Sample(3.0).q - q0).norm(), 1e-15);
  EXPECT_NEAR(wave.Sample(1.5).q(0), 0.5, 1e-15);
  EXPECT_EQ(wave.PhaseAt(0.2), "out");
  EXPECT_EQ(wave.PhaseAt(2.0), "back");
}

}  // namespace
}  // namespace ringtoss
