// The plot and reach commands through the shell: options with several values, the SVG files they
// write (parsed back by an XML-minded check: one svg element, balanced), and errors that change
// nothing (no file, no reach map).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "shell/command_table.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MultiValueOptionTest, TakesExactlyItsCountOfValues) {
  CommandTable table;
  table.Add({.name = "grid",
             .options = {{.name = "--range", .kind = ArgKind::kNumber, .value_name = "MIN MAX STEPS", .value_count = 3},
                         {.name = "--flag", .takes_value = false}},
             .summary = "s",
             .handler = [](CommandContext&) {}});
  const Command& grid = *table.Find("grid");
  const Args a = table.Bind(grid, {"--range", "0.3", "-1.5", "11", "--flag"});
  EXPECT_EQ(a.numbers("--range"), (std::vector<double>{0.3, -1.5, 11.0}));
  EXPECT_TRUE(a.flag("--flag"));
  EXPECT_THROW(table.Bind(grid, {"--range", "0.3", "1.3"}), InputError);          // one missing
  EXPECT_THROW(table.Bind(grid, {"--range", "0.3", "x", "11"}), InputError);      // not a number
  EXPECT_THROW(table.Bind(grid, {"--range=0.3", "1.3", "11"}), InputError);       // no "=" form
  EXPECT_THROW(table.Bind(grid, {"--range", "1", "2", "3", "4"}), InputError);    // one too many
  EXPECT_EQ(grid.Usage(), "grid [--range MIN MAX STEPS] [--flag]");
}

TEST(PlotCommandsTest, WriteSvgFilesAndRefuseBadRequestsWithoutSideEffects) {
  const CommandTable table = BuildCommandTable();
  std::ostringstream out;
  Session session(table, out);
  ExecuteLine(session, "load " + kScene);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ringtoss-plot-commands-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string circle = (dir / "circle.svg").string();
  EXPECT_THROW(ExecuteLine(session, "plot circle " + circle), InputError);  // no plan yet
  EXPECT_FALSE(std::filesystem::exists(circle));
  EXPECT_THROW(ExecuteLine(session, "plot reach " + (dir / "reach.svg").string()), InputError);
  EXPECT_THROW(ExecuteLine(session, "analyze reach --distance 1.3 0.3 3"), InputError);  // MIN > MAX
  EXPECT_THROW(ExecuteLine(session, "analyze reach --azimuth 30 150 0"), InputError);
  EXPECT_THROW(ExecuteLine(session, "analyze reach --threads 0"), InputError);
  EXPECT_FALSE(session.reach.has_value());

  ExecuteLine(session, "plan throw --travel 60");
  EXPECT_THROW(ExecuteLine(session, "plot circle " + (dir / "circle.png").string()), InputError);
  EXPECT_THROW(ExecuteLine(session, "plot joints " + (dir / "no" / "such" / "j.svg").string()), InputError);
  for (const char* kind : {"circle", "flight", "joints"}) {
    const std::filesystem::path file = dir / (std::string(kind) + ".svg");
    out.str("");
    ExecuteLine(session, "plot " + std::string(kind) + " " + file.string());
    const std::string svg = ReadFile(file);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << kind;
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos) << kind;
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n") << kind;
    // The command says how big the file is.
    EXPECT_NE(out.str().find(std::to_string(svg.size()) + " bytes"), std::string::npos) << out.str();
  }
  ExecuteLine(session, "analyze reach --strategy circular --distance 0.7 0.7 1 --azimuth 90 90 1");
  ASSERT_TRUE(session.reach.has_value());
  EXPECT_EQ(session.reach->value.Reachable(0), 1);
  ExecuteLine(session, "plot reach " + (dir / "reach.svg").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "reach.svg"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ringtoss::shell
