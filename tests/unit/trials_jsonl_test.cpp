// Trials as data: JSON quoting of every control byte, a trial's line reading back to the same
// bits (NaN as null included), a torn last line dropped, merges of shards equal to the whole,
// runs that differ refused, per-trial random streams, and RunTrials running only its shard and
// taking known results as done.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/experiments/trials.h"
#include "core/experiments/trials_jsonl.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"
#include "core/text/json.h"
#include "core/text/json_write.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("ringtoss_trials_jsonl_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

TrialsRun SomeRun(std::size_t count) {
  return {.count = count,
          .seed = 3,
          .band = DefaultTrialBand(),
          .ideal_grasp = false,
          .game = "ring_over_peg",
          .scene = "scenes/ring_toss.yaml",
          .setup_fingerprint = "0123456789abcdef",
          .perturb = {}};
}

// A record with awkward numbers: no landing (NaN), a subnormal, a value needing 17 digits.
TrialRecord SomeRecord(const TrialsRun& run, std::size_t index, bool landed) {
  TrialRecord t;
  t.done = true;
  t.offset = DrawTrialOffset(run.band, run.seed, index);
  TossTrialResult& x = t.result;
  x.strategy = "circular";
  x.grasp_style = "push";
  x.planned_landing_error_m = 0.1 + 0.2;
  x.planned_release_time_s = 18.534;
  x.planned_release_position_m = {0.1, -0.2, 1.0 / 3.0};
  x.planned_release_velocity_mps = {4.9e-324, 0.0, -0.0};
  x.throw_joint_acceleration_rad_s2 = 0.6139547207777922;
  x.min_clearance_m = 0.0131;
  x.released = true;
  x.release_time_s = 18.53599999999967;
  x.release_position_m = {1, 2, 3};
  x.release_velocity_mps = {0.8, 0.2, -0.03};
  if (landed) {
    x.landing_point_m = Eigen::Vector3d(0.4, -0.6, 0.25);
    x.landing_error_m = 1.4540150015688886e-4;
    x.on_target = x.success = true;
  } else {
    x.landing_error_m = std::nan("");
    x.miss_code = MissCode::kNeverCameDown;
    x.miss_reason = "the ring never came down through the peg-top height; \"quoted\"\ttab\x1b[0m";
  }
  x.max_slip_m = 2.2952075996397316e-4;
  x.final_position_m = {0.4, -0.6, 0.0};
  x.final_rpy_rad = {0.0, 1e-300, -3.14159};
  x.target_reason = "peg axis meets the ring plane 0.0001 m from the ring centre";
  return t;
}

void WriteLines(const fs::path& path, const std::vector<std::string>& lines, const std::string& tail = "") {
  std::ofstream out(path, std::ios::binary);
  for (const std::string& line : lines) out << line << "\n";
  out << tail;
}

TEST(JsonWriteTest, EveryControlByteIsEscapedAndReadsBack) {
  std::string text = "a\"b\\c/";
  for (int c = 0; c < 0x20; ++c) text += static_cast<char>(c);
  text += '\x7f';
  const std::string quoted = JsonQuote(text);
  for (const char ch : quoted) EXPECT_GE(static_cast<unsigned char>(ch), 0x20u) << quoted;
  EXPECT_EQ(ParseJson(quoted, "test").AsString(), text);
  EXPECT_EQ(JsonNumber(std::nan("")), "null");
  EXPECT_EQ(JsonNumber(-INFINITY), "null");
  EXPECT_EQ(JsonNumber(0.1 + 0.2), "0.30000000000000004");
}

TEST(TrialsJsonlTest, ATrialReadsBackToTheSameBits) {
  const TempDir dir;
  const TrialsRun run = SomeRun(5);
  const TrialRecord landed = SomeRecord(run, 1, true);
  const TrialRecord lost = SomeRecord(run, 4, false);
  WriteLines(dir / "a.jsonl", {TrialsRunJson(run), TrialJson(4, lost, {0, 0, 0}), TrialJson(1, landed, {1, 2, 3})});
  const TrialsFile file = ReadTrialsFile(dir / "a.jsonl");
  EXPECT_TRUE(file.run == run);
  EXPECT_FALSE(file.torn_tail);
  ASSERT_EQ(file.trials.size(), 2u);
  const TossTrialResult& a = file.trials.at(1).result;
  const TossTrialResult& b = file.trials.at(4).result;
  EXPECT_TRUE(SameBits(a.planned_landing_error_m, landed.result.planned_landing_error_m));
  EXPECT_TRUE(SameBits(a.landing_error_m, landed.result.landing_error_m));
  EXPECT_TRUE(SameBits(a.release_time_s, landed.result.release_time_s));
  EXPECT_TRUE(SameBits(a.planned_release_position_m.z(), 1.0 / 3.0));
  EXPECT_TRUE(SameBits(a.planned_release_velocity_mps.x(), 4.9e-324));
  EXPECT_TRUE(SameBits(a.planned_release_velocity_mps.z(), -0.0));
  EXPECT_TRUE(SameBits(a.final_rpy_rad.y(), 1e-300));
  ASSERT_TRUE(a.landing_point_m.has_value());
  EXPECT_TRUE(a.success);
  EXPECT_EQ(a.miss_code, MissCode::kNone);
  EXPECT_TRUE(std::isnan(b.landing_error_m));
  EXPECT_FALSE(b.landing_point_m.has_value());
  EXPECT_EQ(b.miss_code, MissCode::kNeverCameDown);
  EXPECT_EQ(b.miss_reason, lost.result.miss_reason);
  EXPECT_EQ(TrialJson(4, file.trials.at(4), {0, 0, 0}), TrialJson(4, lost, {0, 0, 0}));
}

TEST(TrialsJsonlTest, ATornLastLineIsDroppedAndABadLineNamed) {
  const TempDir dir;
  const TrialsRun run = SomeRun(5);
  const std::string head = TrialsRunJson(run), one = TrialJson(0, SomeRecord(run, 0, true), {0, 0, 0});
  WriteLines(dir / "torn.jsonl", {head, one}, "{\"type\": \"trial\", \"tri");
  const TrialsFile torn = ReadTrialsFile(dir / "torn.jsonl");
  EXPECT_TRUE(torn.torn_tail);
  EXPECT_EQ(torn.trials.size(), 1u);
  EXPECT_EQ(torn.complete_bytes, head.size() + one.size() + 2);

  WriteLines(dir / "bad.jsonl", {head, one, "{\"type\": \"trial\"}", one});
  try {
    ReadTrialsFile(dir / "bad.jsonl");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bad.jsonl").string() + ":3: 'trial': missing");
  }
  WriteLines(dir / "twice.jsonl", {head, one, one});
  EXPECT_THROW(ReadTrialsFile(dir / "twice.jsonl"), InputError);
  WriteLines(dir / "no_run.jsonl", {one});
  EXPECT_THROW(ReadTrialsFile(dir / "no_run.jsonl"), InputError);
  WriteLines(dir / "out_of_run.jsonl", {head, TrialJson(5, SomeRecord(run, 5, true), {0, 0, 0})});
  EXPECT_THROW(ReadTrialsFile(dir / "out_of_run.jsonl"), InputError);  // trial 6 of 5
}

TEST(TrialsJsonlTest, ShardsMergeToTheWholeAndOtherRunsAreRefused) {
  const TempDir dir;
  const TrialsRun run = SomeRun(4);
  std::vector<std::string> even = {TrialsRunJson(run)}, odd = even;
  for (std::size_t i = 0; i < 4; ++i) {
    (i % 2 ? odd : even).push_back(TrialJson(i, SomeRecord(run, i, i != 2), {0, 0, 0}));
  }
  WriteLines(dir / "even.jsonl", even);
  WriteLines(dir / "odd.jsonl", odd);
  const TrialsResult merged = MergeTrialsFiles({ReadTrialsFile(dir / "odd.jsonl"), ReadTrialsFile(dir / "even.jsonl")});
  ASSERT_EQ(merged.trials.size(), 4u);
  EXPECT_FALSE(merged.cancelled);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(merged.trials[i].done);
    EXPECT_EQ(TrialJson(i, merged.trials[i], {0, 0, 0}), TrialJson(i, SomeRecord(run, i, i != 2), {0, 0, 0}));
  }
  const TrialsSummary s = Summarize(merged);
  EXPECT_EQ(s.done, 4u);
  EXPECT_EQ(s.successes, 3u);
  EXPECT_EQ(s.landed, 3u);
  // One shard alone: the rest not done.
  EXPECT_TRUE(MergeTrialsFiles({ReadTrialsFile(dir / "odd.jsonl")}).cancelled);

  TrialsRun other = run;
  other.seed = 4;
  WriteLines(dir / "other.jsonl", {TrialsRunJson(other)});
  EXPECT_THROW(MergeTrialsFiles({ReadTrialsFile(dir / "even.jsonl"), ReadTrialsFile(dir / "other.jsonl")}),
               InputError);
  TrialsRun moved = run;  // the same run with the project elsewhere: accepted
  moved.scene = "/elsewhere/scenes/ring_toss.yaml";
  WriteLines(dir / "moved.jsonl", {TrialsRunJson(moved)});
  EXPECT_NO_THROW(MergeTrialsFiles({ReadTrialsFile(dir / "even.jsonl"), ReadTrialsFile(dir / "moved.jsonl")}));
  // A trial in two files with different results.
  TrialRecord changed = SomeRecord(run, 0, true);
  changed.result.max_slip_m = 0.5;
  WriteLines(dir / "changed.jsonl", {TrialsRunJson(run), TrialJson(0, changed, {0, 0, 0})});
  EXPECT_THROW(MergeTrialsFiles({ReadTrialsFile(dir / "even.jsonl"), ReadTrialsFile(dir / "changed.jsonl")}),
               InputError);
  // A target the seed does not draw for that trial.
  TrialRecord elsewhere = SomeRecord(run, 1, true);
  elsewhere.offset.distance_m += 1e-9;
  WriteLines(dir / "elsewhere.jsonl", {TrialsRunJson(run), TrialJson(1, elsewhere, {0, 0, 0})});
  EXPECT_THROW(MergeTrialsFiles({ReadTrialsFile(dir / "elsewhere.jsonl")}), InputError);
}

TEST(TrialsJsonlTest, ResumingCutsTheTornLineAndRefusesAnotherRun) {
  const TempDir dir;
  const TrialsRun run = SomeRun(3);
  const std::string one = TrialJson(0, SomeRecord(run, 0, true), {0, 0, 0});
  WriteLines(dir / "r.jsonl", {TrialsRunJson(run), one}, "{\"type\": \"tr");
  const TrialsFile before = ReadTrialsFile(dir / "r.jsonl");
  {
    TrialsFileAppender appender(dir / "r.jsonl", run, &before);
    appender.Append(TrialJson(2, SomeRecord(run, 2, false), {0, 0, 0}));
  }
  const TrialsFile after = ReadTrialsFile(dir / "r.jsonl");
  EXPECT_FALSE(after.torn_tail);
  EXPECT_EQ(after.trials.size(), 2u);
  TrialsRun other = run;
  other.count = 4;
  EXPECT_THROW(TrialsFileAppender(dir / "r.jsonl", other, &after), InputError);
  EXPECT_THROW(TrialsFileAppender(dir / "no_such_dir" / "x.jsonl", run, nullptr), InputError);
}

TEST(TrialsTest, EachTrialHasItsOwnStream) {
  const TrialBand band = DefaultTrialBand();
  // Trial 7 is the same whether 8 or 1000 are drawn, and drawn alone.
  const auto few = DrawTrialOffsets(band, 3, 8);
  const auto many = DrawTrialOffsets(band, 3, 1000);
  const BaseOffset alone = DrawTrialOffset(band, 3, 7);
  EXPECT_TRUE(SameBits(few[7].distance_m, many[7].distance_m));
  EXPECT_TRUE(SameBits(alone.azimuth_rad, many[7].azimuth_rad));
  // Neighbouring seeds and indices: unrelated streams (no two of these first draws equal).
  std::vector<std::uint64_t> firsts;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    for (std::size_t i = 0; i < 4; ++i) firsts.push_back(TrialGenerator(seed, i)());
  }
  std::sort(firsts.begin(), firsts.end());
  EXPECT_EQ(std::adjacent_find(firsts.begin(), firsts.end()), firsts.end());
  EXPECT_TRUE(TrialShard({1, 3}).Has(4));
  EXPECT_FALSE(TrialShard({1, 3}).Has(3));
  EXPECT_THROW(CheckTrialShard({3, 3}), InputError);
  EXPECT_THROW(CheckTrialShard({0, 0}), InputError);
}

// RunTrials runs only its shard's trials that are not known, reports each as it ends, and takes
// the known ones as done without running them.
TEST(TrialsTest, RunsItsShardAndTakesKnownResults) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  TossTrialSetup setup;
  setup.execution.ideal_grasp = true;
  TrialsRunOptions options;
  options.shard = {0, 2};  // trials 0 and 2 of 4
  TossTrialResult known;
  known.status = TrialStatus::kPlanFailed;
  known.error = "known";
  options.known.emplace(2, known);
  std::vector<std::size_t> reported;
  options.on_trial_done = [&](std::size_t i, const TrialRecord& record) {
    EXPECT_TRUE(record.done);
    reported.push_back(i);
  };
  const TrialsResult r = RunTrials(loaded.scene, loaded.robot, q, setup, 4, 3, DefaultTrialBand(), {}, options);
  ASSERT_EQ(r.trials.size(), 4u);
  EXPECT_EQ(reported, std::vector<std::size_t>{0});
  EXPECT_TRUE(r.trials[0].done);
  EXPECT_EQ(r.trials[0].result.status, TrialStatus::kRan);
  EXPECT_FALSE(r.trials[1].done);
  EXPECT_TRUE(r.trials[2].done);
  EXPECT_EQ(r.trials[2].result.error, "known");
  EXPECT_FALSE(r.trials[3].done);
  EXPECT_TRUE(SameBits(r.trials[3].offset.distance_m, DrawTrialOffset(DefaultTrialBand(), 3, 3).distance_m));
}

}  // namespace
}  // namespace ringtoss
