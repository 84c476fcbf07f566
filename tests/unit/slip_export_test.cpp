// analyze slip and export slip through the shell: the CSV has one row per analysed sample, from
// the end of the close to the release, each row's margin is 1 − combined, and without an
// execution the simulated columns are empty.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shell/cli.h"

namespace ringtoss::shell {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

TEST(SlipExportTest, OneRowPerSampleWithMarginOneMinusCombined) {
  const std::filesystem::path csv = std::filesystem::temp_directory_path() / "ringtoss_slip_export_test.csv";
  std::filesystem::remove(csv);
  const std::string scene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";
  std::vector<std::string> args = {"ringtoss", scene, "-c", "plan", "-c", "analyze slip --table --every 100",
                                   "-c", "export slip " + csv.string()};
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::istringstream in;
  std::ostringstream out, err;
  ASSERT_EQ(RunMain(static_cast<int>(argv.size()), argv.data(), false, in, out, err), 0) << err.str();
  const std::string text = out.str();
  const size_t at = text.find("slip.samples: ");
  ASSERT_NE(at, std::string::npos);
  const long samples = std::stol(text.substr(at + 14));
  EXPECT_GT(samples, 1000);
  EXPECT_NE(text.find("exported " + std::to_string(samples) + " slip samples"), std::string::npos);

  std::ifstream file(csv);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  ASSERT_EQ(static_cast<long>(lines.size()), samples + 4);  // 3 comment lines and the header
  const std::vector<std::string> header = SplitCsv(lines[3]);
  ASSERT_EQ(header.size(), 17u);
  EXPECT_EQ(header[13], "margin");
  for (size_t k = 4; k < lines.size(); k += 997) {
    const std::vector<std::string> row = SplitCsv(lines[k]);
    ASSERT_EQ(row.size(), 17u) << lines[k];
    EXPECT_NEAR(std::stod(row[13]), 1.0 - std::stod(row[12]), 2e-9) << lines[k];
    EXPECT_EQ(row[15], "");
    EXPECT_EQ(row[16], "");
  }
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace ringtoss::shell
