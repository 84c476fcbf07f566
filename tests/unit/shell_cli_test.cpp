// The command line, batch error handling, state preservation on errors, and completion.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "shell/cli.h"
#include "shell/completion.h"
#include "shell/script_runner.h"

namespace ringtoss::shell {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

struct ShellRun {
  int status;
  std::string out;
  std::string err;
};

ShellRun RunShell(std::vector<std::string> args, const std::string& input = "", bool terminal = false) {
  args.insert(args.begin(), "ringtoss");
  std::vector<const char*> argv;
  for (const auto& arg : args) argv.push_back(arg.c_str());
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  const int status = RunMain(static_cast<int>(argv.size()), argv.data(), terminal, in, out, err);
  return {status, out.str(), err.str()};
}

// A stream buffer that takes nothing, as stdout on a full disk.
class FullBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

TEST(CliTest, OutputThatCannotBeWrittenIsAnError) {
  FullBuffer full;
  std::ostream out(&full);
  std::istringstream in;
  std::ostringstream err;
  const char* argv[] = {"ringtoss", "-c", "echo hello"};
  EXPECT_EQ(RunMain(3, argv, false, in, out, err), 1);
  EXPECT_EQ(err.str(), "ringtoss: error: cannot write standard output\n");
  // A script stops at the first line whose output is lost.
  std::ostream out2(&full);
  std::istringstream script("echo one\necho two\n");
  std::ostringstream err2;
  const char* argv2[] = {"ringtoss"};
  EXPECT_EQ(RunMain(1, argv2, false, script, out2, err2), 1);
  EXPECT_EQ(err2.str(), "<stdin>:1: error: cannot write the output\nringtoss: error: cannot write standard output\n");
}

// A line without end (stdin from /dev/zero, a binary file) is an error, not gigabytes of memory.
TEST(CliTest, AnEndlessLineIsAnError) {
  const ShellRun run = RunShell({}, std::string(200'000, 'a'));
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "<stdin>:1: error: line longer than 65536 bytes (not a script?)\n");
  const ShellRun prompt = RunShell({"--interactive"}, "echo a\n" + std::string(200'000, 'b') + "\necho never\n");
  EXPECT_EQ(prompt.status, 0);
  EXPECT_EQ(prompt.err, "error: line longer than 65536 bytes (not a script?); stopped reading\n");
}

TEST(CliTest, VersionAndHelp) {
  EXPECT_EQ(RunShell({"--version"}).out, std::string("ringtoss ") + RINGTOSS_VERSION + "\n");
  const ShellRun help = RunShell({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: ringtoss [SCENE.yaml]"), std::string::npos);
}

TEST(CliTest, BadCommandLinesExitOne) {
  EXPECT_EQ(RunShell({"--frobnicate"}).status, 1);
  EXPECT_EQ(RunShell({"-c"}).status, 1);
  EXPECT_EQ(RunShell({"--batch", "--interactive"}).status, 1);
  EXPECT_EQ(RunShell({"a.yaml", "b.yaml"}).err,
            "ringtoss: error: two scene files given ('a.yaml' and 'b.yaml'); load one, or use -c 'load FILE'\n");
}

TEST(CliTest, CommandsRunInOrderAndTheFirstErrorStops) {
  const ShellRun run = RunShell({"-c", "echo one", "-c", "fk nowhere", "-c", "echo three"});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.out, "one\n");
  EXPECT_EQ(run.err, "-c:2: error: fk: no scene loaded (use 'load SCENE.yaml')\n");
}

TEST(CliTest, StdinIsABatchScriptWhenNotATerminal) {
  const ShellRun run = RunShell({}, "echo a\n\n# comment\nbogus\necho never\n");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.out, "a\n");
  EXPECT_EQ(run.err, "<stdin>:4: error: unknown command 'bogus' (type 'help' for the list)\n");
}

TEST(CliTest, InteractiveModeReportsErrorsAndGoesOn) {
  const ShellRun run = RunShell({"--interactive"}, "bogus\necho after\nquit\necho never\n");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out, "ringtoss> ringtoss> after\nringtoss> ");
  EXPECT_EQ(run.err, "error: unknown command 'bogus' (type 'help' for the list)\n");
}

TEST(CliTest, AMissingSceneFileIsOneLocatedError) {
  const ShellRun run = RunShell({"no/such/scene.yaml", "-c", "quit"});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("no/such/scene.yaml: error: ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
}

TEST(CliTest, ASceneLoadsAndFkPrintsTheFlange) {
  const ShellRun run = RunShell({kScene, "-c", "set joints 0 0 0 0 0 0 0 0 0", "-c", "fk iiwa_link_7"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("frame: iiwa_link_7\nxyz_m: 0.000000 0.000000 1.261000\n"), std::string::npos) << run.out;
}

TEST(SessionTest, FailedCommandsLeaveTheStateUnchanged) {
  const CommandTable table = BuildCommandTable();
  std::ostringstream out;
  Session session(table, out);
  ExecuteLine(session, "load " + kScene);
  const Eigen::VectorXd q = session.scene->q();
  const Eigen::Isometry3d X_WRing = session.scene->scene().ring.X_WRing;
  for (const char* bad : {"set joint iiwa_joint_2 3.0", "set joint iiwa_joint_2 200 deg", "set joints 0 0 0",
                          "set joints 0 0 0 0 0 0 0 0 9", "set joint nope 0", "set joint wsg_finger_left_joint 1 deg",
                          "set ring pose 1 2", "set ring pose 1 2 3 4", "set ring pose 1 2 3 nan 0 0",
                          "load /no/such.yaml"}) {
    EXPECT_THROW(ExecuteLine(session, bad), Error) << bad;
    EXPECT_EQ(session.scene->q(), q) << bad;
    EXPECT_TRUE(session.scene->scene().ring.X_WRing.isApprox(X_WRing)) << bad;
  }
  ExecuteLine(session, "set joint iiwa_joint_2 90 deg");
  EXPECT_NEAR(session.scene->q()(1), M_PI / 2, 1e-15);
}

// Refused inputs to the running world change nothing, so stepping goes on: a launch from 1e300 m
// left the ring at 'overflow', and a followed CSV with knots 1e-300 s apart or velocities of 1e300
// was accepted and failed every later step until a reset.
TEST(SessionTest, RefusedWorldInputsLeaveTheWorldSteppable) {
  const CommandTable table = BuildCommandTable();
  std::ostringstream out;
  Session session(table, out);
  ExecuteLine(session, "load " + kScene);
  ExecuteLine(session, "step 10");
  const BodyState ring = session.world->body_state(SceneBody::kRing);
  const double t_s = session.world->time_s();
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("ringtoss_refused_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string header = "time_s,iiwa_joint_1_pos,iiwa_joint_1_vel\n";
  std::ofstream(folder / "close_knots.csv") << header << "0,0,0\n1e-300,0.5,0\n";
  std::ofstream(folder / "huge_velocity.csv") << header << "0,0,1e300\n1,0.1,0\n";
  std::ofstream(folder / "fast.csv") << header << "0,0,0\n0.01,1,0\n";
  for (const std::string& bad : std::vector<std::string>{"launch ring 1e300 1e300 1e300 0 0 0", "launch ring 0 0 2000 0 0 0", "launch ring 0 0 1 0 0 1e300",
        "launch ring 0 0 1 200 0 0", "set ring velocity 0 0 0 5000 0 0", "set ring pose 1e300 0 0",
        "follow " + (folder / "close_knots.csv").string(), "follow " + (folder / "huge_velocity.csv").string(),
        "follow " + (folder / "fast.csv").string()}) {
    EXPECT_THROW(ExecuteLine(session, bad), Error) << bad;
    EXPECT_EQ(session.world->time_s(), t_s) << bad;
    EXPECT_TRUE(session.world->body_state(SceneBody::kRing).X_WB.isApprox(ring.X_WB)) << bad;
    EXPECT_NO_THROW(ExecuteLine(session, "step")) << "after " << bad;
    ExecuteLine(session, "reset");
    ExecuteLine(session, "step 10");
  }
  std::filesystem::remove_all(folder);
}

TEST(CompletionTest, CompletesCommandsArgumentsAndNames) {
  const CommandTable table = BuildCommandTable();
  std::ostringstream out;
  Session session(table, out);
  EXPECT_EQ(Complete(session, "").candidates.size(), 29u);  // first words of every command
  EXPECT_EQ(Complete(session, "ja").candidates, (std::vector<std::string>{"jacobian"}));
  EXPECT_EQ(Complete(session, "set j").candidates, (std::vector<std::string>{"joint", "joints"}));
  EXPECT_EQ(Complete(session, "set ring ").candidates, (std::vector<std::string>{"pose", "velocity"}));
  // help takes a command of several words: after "help set " come set's subcommands.
  EXPECT_EQ(Complete(session, "help set ri").candidates, (std::vector<std::string>{"ring"}));
  EXPECT_EQ(Complete(session, "help set ring ").candidates, (std::vector<std::string>{"pose", "velocity"}));
  EXPECT_EQ(Complete(session, "help pl").candidates, (std::vector<std::string>{"plan", "plot"}));
  EXPECT_EQ(Complete(session, "show ri").candidates, (std::vector<std::string>{"ring"}));
  EXPECT_EQ(Complete(session, "help so").candidates, (std::vector<std::string>{"source"}));
  // Names come from the loaded robot.
  EXPECT_TRUE(Complete(session, "fk iiwa").candidates.empty());
  ExecuteLine(session, "load " + kScene);
  EXPECT_EQ(Complete(session, "set joint iiwa_joint_").candidates.size(), 7u);
  const Completion fk = Complete(session, "fk iiwa_link_");
  EXPECT_EQ(fk.word_begin, 3u);
  EXPECT_EQ(fk.partial, "iiwa_link_");
  EXPECT_GE(fk.candidates.size(), 8u);
  EXPECT_EQ(Complete(session, "set joint iiwa_joint_1 30 ").candidates, (std::vector<std::string>{"deg", "rad"}));
  // Paths.
  session.base_dir = RINGTOSS_SOURCE_DIR;
  EXPECT_EQ(Complete(session, "load scenes/ring_toss.y").candidates,
            (std::vector<std::string>{"scenes/ring_toss.yaml"}));
  EXPECT_EQ(Complete(session, "source scen").candidates, (std::vector<std::string>{"scenes/"}));
  EXPECT_EQ(CommonPrefix({"joint", "joints"}), "joint");
}

}  // namespace
}  // namespace ringtoss::shell
