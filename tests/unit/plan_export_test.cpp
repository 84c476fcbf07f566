// The shell's exports of a plan and an execution, read back and checked against what produced
// them: the trajectory CSV against the plan's own trajectory, the JSON's shape, and the flight CSV
// against the integrator's discrete free flight.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>  // getpid: a folder per test process

#include "core/flight/flight.h"
#include "core/trajectory/trajectory_csv.h"
#include "shell/command_table.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class PlanExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("ringtoss_export_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    shell::ExecuteLine(session_, std::string("load ") + kScenePath);
    shell::ExecuteLine(session_, "plan throw --travel 60");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  const shell::CommandTable table_ = shell::BuildCommandTable();
  std::ostringstream out_;
  shell::Session session_{table_, out_};
  std::filesystem::path dir_;
};

TEST_F(PlanExportTest, TrajectoryCsvReadsBackAsThePlan) {
  const std::filesystem::path csv = dir_ / "plan.csv";
  shell::ExecuteLine(session_, "export trajectory " + csv.string());
  const RobotModel& robot = session_.scene->robot();
  const JointTrajectory read = ReadTrajectoryCsv(csv, robot);
  const JointTrajectory planned = session_.plan->value.Trajectory(robot);
  EXPECT_EQ(read.joint_names(), planned.joint_names());
  EXPECT_NEAR(read.duration_s(), planned.duration_s(), 1e-9);
  for (double f : {0.0, 0.1, 0.33, 0.5, 0.77, 0.9, 1.0}) {
    const double t = planned.start_time_s() + f * planned.duration_s();
    const JointSample a = planned.Sample(t), b = read.Sample(t - planned.start_time_s() + read.start_time_s());
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-8) << "at " << t;
    // The file holds 1 ms samples; the quintics through them bend a little from the plan's own.
    EXPECT_LT((a.qd - b.qd).cwiseAbs().maxCoeff(), 1e-5) << "at " << t;
  }
  // The release command travels with the file.
  EXPECT_TRUE(std::isfinite(read.GripperWidthAt_m(session_.plan->value.release_command_time_s + 1e-6)));
  EXPECT_EQ(read.PhaseAt(session_.plan->value.release_time_s + 1e-6), "follow-through");
}

TEST_F(PlanExportTest, TrajectoryJsonHasTheRosShape) {
  const std::filesystem::path json = dir_ / "plan.json";
  shell::ExecuteLine(session_, "export trajectory " + json.string());
  const std::string text = ReadText(json);
  EXPECT_EQ(text.rfind("{\n  \"joint_names\": [\"iiwa_joint_1\"", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("\"points\": ["), std::string::npos);
  EXPECT_NE(text.find("\"time_from_start\": {\"sec\": "), std::string::npos);
}

TEST_F(PlanExportTest, FlightCsvFollowsTheDiscreteFreeFlight) {
  shell::ExecuteLine(session_, "execute --ideal-grasp");
  const std::filesystem::path csv = dir_ / "flight.csv";
  shell::ExecuteLine(session_, "export flight " + csv.string());
  std::istringstream lines(ReadText(csv));
  std::string line;
  std::vector<std::vector<double>> rows;
  int comments = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("#", 0) == 0) {
      ++comments;
      continue;
    }
    if (line.rfind("time_s,", 0) == 0) continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    ASSERT_EQ(row.size(), 13u) << line;
    rows.push_back(row);
  }
  EXPECT_EQ(comments, 2);
  ASSERT_EQ(rows.size(), session_.execution->value.flight.size());
  // The first 0.1 s after the release (no contact yet) is free flight from the first row.
  const Eigen::Vector3d p0(rows[0][1], rows[0][2], rows[0][3]);
  const Eigen::Vector3d v0(rows[0][7], rows[0][8], rows[0][9]);
  const double h = 0.001;
  for (int n : {1, 10, 50, 100}) {
    const Eigen::Vector3d p(rows[n][1], rows[n][2], rows[n][3]);
    // The round ring's centre is its centre of mass, which flies free.
    EXPECT_LT((p - DiscreteFlightPosition(p0, v0, session_.scene->scene().gravity_W, h, n)).norm(), 2e-8) << n;
    EXPECT_NEAR(rows[n][0] - rows[0][0], n * h, 1e-9);
  }
}

TEST_F(PlanExportTest, ExportsNeedTheRightExtension) {
  EXPECT_THROW(shell::ExecuteLine(session_, "export trajectory " + (dir_ / "plan.txt").string()), InputError);
  EXPECT_THROW(shell::ExecuteLine(session_, "export flight " + (dir_ / "flight.csv").string()), InputError);
}

}  // namespace
}  // namespace ringtoss
