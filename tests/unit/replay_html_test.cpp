// The replay page's data (core/plot/replay_html.h), read back from the HTML: the executed run's
// frames with the release step kept exactly and C++'s check values; the plan alone carried by the
// hand and then on its discrete flight to the goal; a mesh visual drawn as the link's collision
// shapes with a note; and the errors. (The page in a browser: tests/browser.)

#include "core/plot/replay_html.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/text/json.h"
#include "shell/command_table.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss {
namespace {

const char* const kFakeThree = "var THREE = {};";

JsonValue PageData(const std::string& html) {
  const std::string start = "window.RINGTOSS_DATA = ";
  const std::size_t a = html.find(start);
  const std::size_t b = html.find(";\n</script>", a);
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  return ParseJson(html.substr(a + start.size(), b - a - start.size()), "data");
}

Eigen::Vector3d Vec3(const JsonValue& v) {
  const auto& a = v.AsArray();
  return {a.at(0).AsNumber(), a.at(1).AsNumber(), a.at(2).AsNumber()};
}

class ReplayHtmlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    shell::ExecuteLine(session_, "load " RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
    shell::ExecuteLine(session_, "plan");
  }
  plot::ReplayInput Input(const RobotModel& robot) {
    plot::ReplayInput in{
        .scene = session_.scene->scene(), .robot = robot, .plan = session_.plan->value, .q_start = session_.scene->q()};
    in.three_js = kFakeThree;
    in.title = "test";
    in.gripper_closed_gap_m = session_.RequireWorld().gripper_min_width_m();
    return in;
  }
  const shell::CommandTable table_ = shell::BuildCommandTable();
  std::ostringstream out_;
  shell::Session session_{table_, out_};
};

TEST_F(ReplayHtmlTest, ExecutedRunKeepsTheReleaseStepAndItsState) {
  shell::ExecuteLine(session_, "execute");
  plot::ReplayInput in = Input(session_.scene->robot());
  in.report = &session_.execution->value;
  in.recording = &session_.run_recording->value;
  const plot::ReplayPage page = plot::BuildReplayPage(in);
  EXPECT_NE(page.html.find(kFakeThree), std::string::npos);
  EXPECT_TRUE(page.notes.empty()) << page.notes.front();
  const JsonValue d = PageData(page.html);
  EXPECT_EQ(d.At("mode").AsString(), "executed");
  const JsonValue& frames = d.At("frames");
  const auto& t = frames.At("t").AsArray();
  ASSERT_EQ(t.size(), page.frames);
  EXPECT_EQ(frames.At("q").AsArray().size(), 9 * t.size());
  EXPECT_EQ(frames.At("pose").AsArray().size(), 7 * t.size());
  EXPECT_EQ(frames.At("contacts").At("start").AsArray().size(), t.size() + 1);
  // 5 ms frames over the run, strictly increasing, and the measured release among them.
  EXPECT_NEAR(static_cast<double>(t.size()), session_.run_recording->value.steps.back().t_s / 0.005, 4.0);
  for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GT(t[i].AsNumber(), t[i - 1].AsNumber()) << i;
  const double release_s = session_.execution->value.release_time_s;
  const JsonValue& check = d.At("check");
  const std::size_t k = static_cast<std::size_t>(check.At("release_frame").AsNumber());
  EXPECT_NEAR(t[k].AsNumber(), release_s, 1e-6);
  EXPECT_NEAR(d.At("timeline").At("release").AsNumber(), release_s, 1e-6);
  const RunStep& step = session_.run_recording->value.steps[NearestStep(session_.run_recording->value, release_s)];
  EXPECT_LT((Vec3(check.At("thrown")) - step.thrown.X_WB.translation()).norm(), 1e-5);
  const auto& pose = frames.At("pose").AsArray();
  EXPECT_NEAR(pose[7 * k + 2].AsNumber(), step.thrown.X_WB.translation().z(), 1e-5);
  // The simulated flight is drawn from the release to the rest.
  EXPECT_GT(d.At("lines").At("simulated").AsArray().size(), 3u * 50);
  EXPECT_EQ(d.At("figures").AsArray().size(), 12u);
}

TEST_F(ReplayHtmlTest, PlanAloneIsCarriedThenFliesToTheGoal) {
  const plot::ReplayPage page = plot::BuildReplayPage(Input(session_.scene->robot()));
  const JsonValue d = PageData(page.html);
  EXPECT_EQ(d.At("mode").AsString(), "plan");
  const TossPlan& plan = session_.plan->value;
  const auto& t = d.At("frames").At("t").AsArray();
  const auto& pose = d.At("frames").At("pose").AsArray();
  const std::size_t k = static_cast<std::size_t>(d.At("check").At("release_frame").AsNumber());
  EXPECT_NEAR(t[k].AsNumber(), plan.release_time_s, 1e-9);
  const Eigen::Vector3d p_release(pose[7 * k].AsNumber(), pose[7 * k + 1].AsNumber(), pose[7 * k + 2].AsNumber());
  EXPECT_LT((p_release - plan.throw_plan.X_WHeld_release.translation()).norm(), 1e-5);
  // Just before the release the hand carries it there (forward kinematics of the planned q).
  const Eigen::Vector3d p_before(pose[7 * (k - 1)].AsNumber(), pose[7 * (k - 1) + 1].AsNumber(),
                                 pose[7 * (k - 1) + 2].AsNumber());
  EXPECT_LT((p_before - p_release).norm(), 0.006 * plan.throw_plan.v_release_W.norm() + 1e-4);
  // The last frame: the flight's end, at the goal (the plan's landing error is 0).
  const std::size_t n = t.size() - 1;
  const Eigen::Vector3d p_end(pose[7 * n].AsNumber(), pose[7 * n + 1].AsNumber(), pose[7 * n + 2].AsNumber());
  EXPECT_LT((p_end - plan.p_goal_W).norm(), 1e-3) << p_end.transpose();
  // At t = 0 it lies where the scene puts it.
  EXPECT_LT((Eigen::Vector3d(pose[0].AsNumber(), pose[1].AsNumber(), pose[2].AsNumber()) -
             session_.scene->scene().ring.X_WRing.translation())
                .norm(),
            1e-5);
}

TEST_F(ReplayHtmlTest, MeshVisualIsDrawnAsTheCollisionShapesWithANote) {
  std::ifstream in(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  // The flange's visual (its collision has the same geometry, followed by no material).
  const std::string geometry = "<geometry><cylinder radius=\"0.04\" length=\"0.025\"/></geometry>";
  const std::size_t at = urdf.find(geometry + "\n      <material");
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, geometry.size(), "<geometry><mesh filename=\"package://x/flange.stl\"/></geometry>");
  const RobotModel robot = RobotModel::FromUrdfString(urdf, "mesh.urdf");
  ASSERT_EQ(robot.links()[robot.GetLinkIndex("iiwa_link_7")].mesh_visuals.size(), 1u);
  const plot::ReplayPage page = plot::BuildReplayPage(Input(robot));
  ASSERT_EQ(page.notes.size(), 1u);
  EXPECT_EQ(page.notes[0],
            "link iiwa_link_7: visual mesh package://x/flange.stl is not read; drawn as its collision shapes");
  const JsonValue d = PageData(page.html);
  const JsonValue& link7 = d.At("robot").At("links").AsArray()[robot.GetLinkIndex("iiwa_link_7")];
  const auto& shapes = link7.At("shapes").AsArray();
  ASSERT_EQ(shapes.size(), 1u);  // its one collision cylinder
  EXPECT_EQ(shapes[0].At("type").AsString(), "cylinder");
  EXPECT_EQ(shapes[0].At("radius").AsNumber(), 0.04);
  EXPECT_EQ(d.At("notes").AsArray().size(), 1u);
}

TEST_F(ReplayHtmlTest, BadInput) {
  plot::ReplayInput in = Input(session_.scene->robot());
  shell::ExecuteLine(session_, "execute");
  in.report = &session_.execution->value;  // without its recording
  EXPECT_THROW(plot::BuildReplayPage(in), InputError);
  in.report = nullptr;
  in.frame_period_s = 0.5;
  EXPECT_THROW(plot::BuildReplayPage(in), InputError);
  in.frame_period_s = 0.005;
  in.three_js = "var x;";
  EXPECT_THROW(plot::BuildReplayPage(in), InputError);
  in.three_js = "var THREE = '</script>';";
  EXPECT_THROW(plot::BuildReplayPage(in), InputError);
}

// The page replaces the file whole (temporary file, then rename): another hard link to the old
// page keeps it, which writing in place would have truncated under it.
TEST(ReplayPageFileTest, ANewPageReplacesTheFileInsteadOfRewritingIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ringtoss_replay_file_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  plot::ReplayPage page;
  page.html = std::string(1000, 'a');
  plot::WriteReplayPage(dir / "r.html", page);
  fs::create_hard_link(dir / "r.html", dir / "link.html");
  page.html = "b";
  plot::WriteReplayPage(dir / "r.html", page);
  EXPECT_EQ(fs::file_size(dir / "link.html"), 1000u);
  EXPECT_EQ(fs::file_size(dir / "r.html"), 1u);
  EXPECT_THROW(plot::WriteReplayPage(dir / "no_such_dir" / "r.html", page), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringtoss
