// export log: the executed run written per step, read back and compared with what `state` prints
// at three instants (the end of the run, and two instants replayed by following the exported JSON
// trajectory); the JSON log's shape; the --every selection keeping both release instants.

#include "core/execution/run_log.h"

#include <gtest/gtest.h>
#include <unistd.h>  // getpid: a folder per test process

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/text/json.h"
#include "shell/command_table.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;
const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

// What `state` prints, as numbers by key: "t_s", "JOINT.q", "JOINT.qd", "JOINT.effort",
// "ring.x" .. "ring.yaw", "ring.vx" .. "ring.vz", "gripper.width_m", "gripper.force_N".
std::map<std::string, double> ParseState(const std::string& text) {
  std::map<std::string, double> v;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "t_s:") {
      words >> v["t_s"];
    } else if (first.rfind("iiwa_joint_", 0) == 0 || first.rfind("wsg_finger_", 0) == 0) {
      words >> v[first + ".q"] >> v[first + ".qd"] >> v[first + ".effort"];
    } else if (first == "ring.pose:") {
      std::string label;
      words >> label >> v["ring.x"] >> v["ring.y"] >> v["ring.z"] >> label >> v["ring.roll"] >> v["ring.pitch"] >>
          v["ring.yaw"];
    } else if (first == "ring.v_mps:") {
      words >> v["ring.vx"] >> v["ring.vy"] >> v["ring.vz"];
    } else if (first == "gripper.width_m:") {
      words >> v["gripper.width_m"];
    } else if (first == "gripper.force_N:") {
      words >> v["gripper.force_N"];
    }
  }
  return v;
}

// The log column holding a `state` key.
std::string LogColumn(const std::string& key) {
  static const std::map<std::string, std::string> ring = {{"ring.x", "ring_x_m"},
                                                          {"ring.y", "ring_y_m"},
                                                          {"ring.z", "ring_z_m"},
                                                          {"ring.roll", "ring_roll_rad"},
                                                          {"ring.pitch", "ring_pitch_rad"},
                                                          {"ring.yaw", "ring_yaw_rad"},
                                                          {"ring.vx", "ring_vx_mps"},
                                                          {"ring.vy", "ring_vy_mps"},
                                                          {"ring.vz", "ring_vz_mps"},
                                                          {"gripper.width_m", "gripper_width_m"},
                                                          {"gripper.force_N", "gripper_force_N"},
                                                          {"t_s", "time_s"}};
  if (const auto it = ring.find(key); it != ring.end()) return it->second;
  const std::size_t dot = key.rfind('.');
  const std::string joint = key.substr(0, dot), field = key.substr(dot + 1);
  return joint + (field == "q" ? "_pos" : field == "qd" ? "_vel" : "_effort");
}

class RunLogTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("ringtoss_run_log_" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    out_ = new std::ostringstream;
    session_ = new shell::Session(table_, *out_);
    Run("load " + std::string(kScenePath));
    Run("plan");
    Run("execute");
    end_state_ = new std::string(Run("state"));
    Run("export log " + (*dir_ / "run.csv").string());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete session_;
    delete out_;
    delete dir_;
    delete end_state_;
  }
  // Runs a line, returns what it printed.
  static std::string Run(const std::string& line) {
    out_->str("");
    shell::ExecuteLine(*session_, line);
    return out_->str();
  }
  // The log row at time t (to the 9 written decimals).
  static std::size_t RowAt(const RunLogTable& log, double t_s) {
    for (std::size_t r = 0; r < log.rows.size(); ++r) {
      if (std::abs(log.Number(r, "time_s") - t_s) < 1e-7) return r;
    }
    ADD_FAILURE() << "no log row at t = " << t_s;
    return 0;
  }
  static void ExpectRowMatchesState(const RunLogTable& log, std::size_t row, const std::string& state_text,
                                    double tolerance, double effort_tolerance) {
    const auto state = ParseState(state_text);
    ASSERT_GE(state.size(), 1u + 9 * 3 + 9 + 2) << state_text;
    for (const auto& [key, value] : state) {
      const bool effort = key.size() > 7 && key.compare(key.size() - 7, 7, ".effort") == 0;
      // `state` prints 6 decimals (±5e-7).
      EXPECT_NEAR(log.Number(row, LogColumn(key)), value, (effort ? effort_tolerance : tolerance) + 5e-7)
          << key << " at t = " << log.Number(row, "time_s");
    }
  }

  static inline const shell::CommandTable table_ = shell::BuildCommandTable();
  static inline std::ostringstream* out_ = nullptr;
  static inline shell::Session* session_ = nullptr;
  static inline fs::path* dir_ = nullptr;
  static inline std::string* end_state_ = nullptr;
};

TEST_F(RunLogTest, CsvReadsBackAsTheStateAtThreeInstants) {
  const RunLogTable log = ReadRunLogCsv(*dir_ / "run.csv");
  ASSERT_EQ(log.rows.size(), session_->run_recording->value.steps.size());  // every step by default
  // 1. The end of the run: `state` right after `execute`, the last row, the same numbers.
  const double end_s = ParseState(*end_state_).at("t_s");
  EXPECT_NEAR(log.Number(log.rows.size() - 1, "time_s"), end_s, 1e-6);
  ExpectRowMatchesState(log, log.rows.size() - 1, *end_state_, 0.0, 0.0);
  // 2, 3. Mid-run, before the fingers reach the ring: the run again by following the exported
  // JSON trajectory (the plan's samples to 9 decimals). Measured beyond `state`'s rounding:
  // 2e-8 in q, qd and the ring, 9e-6 N*m in the efforts; the bounds allow 5x.
  Run("export trajectory " + (*dir_ / "plan.json").string());
  Run("reset");
  Run("follow " + (*dir_ / "plan.json").string());
  Run("run 0.5");
  ExpectRowMatchesState(log, RowAt(log, 0.5), Run("state"), 1e-7, 5e-5);
  Run("run 0.75");
  ExpectRowMatchesState(log, RowAt(log, 1.25), Run("state"), 1e-7, 5e-5);
  // The phases come from the plan's segments.
  EXPECT_EQ(log.rows[RowAt(log, 0.5)][log.Column("phase")], "pregrasp");
  for (const PlanSegment& segment : session_->plan->value.segments) {
    const double middle_s = std::round(500.0 * (segment.start_time_s + segment.end_time_s)) / 1000.0;
    if (middle_s > segment.start_time_s + 5e-4 && middle_s < segment.end_time_s - 5e-4 && middle_s < end_s) {
      EXPECT_EQ(log.rows[RowAt(log, middle_s)][log.Column("phase")], PlanPhaseName(segment.phase)) << middle_s;
    }
  }
}

TEST_F(RunLogTest, ContactSummariesSayWhoTouchesWhom) {
  const RunLogTable log = ReadRunLogCsv(*dir_ / "run.csv");
  const ExecutionReport& r = session_->execution->value;
  // While held (between the close and the release) the pads squeeze the ring.
  const std::size_t held = RowAt(log, r.release_time_s - 1.0);
  EXPECT_GE(log.Number(held, "robot_ring_contacts"), 2);
  EXPECT_GT(log.Number(held, "robot_ring_force_N"), 10.0);
  const std::string links = log.rows[held][log.Column("robot_ring_links")];
  EXPECT_NE(links.find("wsg_finger_left"), std::string::npos) << links;
  EXPECT_NE(links.find("wsg_finger_right"), std::string::npos) << links;
  // Before the approach the ring lies on the platform, touched by nothing else: its weight.
  const std::size_t lying = RowAt(log, 0.1);
  EXPECT_EQ(log.Number(lying, "robot_ring_contacts"), 0);
  EXPECT_GE(log.Number(lying, "ring_scene_contacts"), 1);
  EXPECT_NEAR(log.Number(lying, "ring_scene_force_N"), 0.001 * 9.81, 1e-4);
  // No contact is known before the first step.
  EXPECT_EQ(log.Number(0, "ring_scene_contacts"), 0);
  // After the release the robot does not touch the ring again (the report says so too).
  EXPECT_FALSE(r.robot_touched_after_release);
  for (std::size_t row = RowAt(log, r.release_time_s + 0.01); row < log.rows.size(); ++row) {
    ASSERT_EQ(log.Number(row, "robot_ring_contacts"), 0) << log.Number(row, "time_s");
  }
}

TEST_F(RunLogTest, EveryKeepsBothReleaseInstantsAndJsonHasTheSameSteps) {
  const fs::path csv = *dir_ / "every.csv", json = *dir_ / "every.json";
  Run("export log " + csv.string() + " --every 0.25");
  Run("export log " + json.string() + " --every 0.25");
  const RunLogTable log = ReadRunLogCsv(csv);
  const ExecutionReport& r = session_->execution->value;
  const double planned_s = session_->plan->value.release_time_s;
  // The grid, plus the measured and planned releases.
  const double end_s = session_->run_recording->value.steps.back().t_s;
  EXPECT_EQ(log.rows.size(), static_cast<std::size_t>(std::floor(end_s / 0.25)) + 1 + 1 + 2);
  RowAt(log, r.release_time_s);
  RowAt(log, planned_s);
  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  const JsonValue doc = ParseJson(text.str(), json.string());
  const auto& steps = doc.At("steps").AsArray();
  ASSERT_EQ(steps.size(), log.rows.size());
  EXPECT_NEAR(doc.At("release_time_s").AsNumber(), r.release_time_s, 1e-9);
  EXPECT_EQ(doc.At("joint_names").AsArray().size(), 9u);
  for (std::size_t i : {std::size_t{0}, steps.size() / 2, steps.size() - 1}) {
    EXPECT_EQ(steps[i].At("t_s").AsNumber(), log.Number(i, "time_s"));
    EXPECT_EQ(steps[i].At("q").AsArray()[3].AsNumber(), log.Number(i, "iiwa_joint_4_pos"));
    EXPECT_EQ(steps[i].At("ring").At("xyz_m").AsArray()[2].AsNumber(), log.Number(i, "ring_z_m"));
    EXPECT_EQ(steps[i].At("contacts").At("robot_ring").At("count").AsNumber(), log.Number(i, "robot_ring_contacts"));
  }
}

// A new log replaces the file whole (temporary file, then rename): another hard link to the old
// file keeps the old log, which writing in place (truncate, write) would have changed under it.
TEST_F(RunLogTest, ANewLogReplacesTheFileInsteadOfRewritingIt) {
  const fs::path path = *dir_ / "replace.csv", link = *dir_ / "replace_link.csv";
  Run("export log " + path.string());
  const std::uintmax_t old_size = fs::file_size(path);
  fs::create_hard_link(path, link);
  Run("export log " + path.string() + " --every 0.5");
  EXPECT_EQ(fs::file_size(link), old_size);
  EXPECT_LT(fs::file_size(path), old_size);
}

TEST_F(RunLogTest, BadInput) {
  EXPECT_THROW(Run("export log " + (*dir_ / "x.txt").string()), InputError);
  EXPECT_THROW(Run("export log " + (*dir_ / "x.csv").string() + " --every 0"), InputError);
  try {
    Run("export log " + (*dir_ / "no_such_dir" / "x.csv").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write run log: No such file or directory"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ParseRunLogCsv("time_s,a\n1,2\n3\n", "t.csv"), InputError);
}

}  // namespace
}  // namespace ringtoss
