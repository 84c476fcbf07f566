// The scene's `air:` section: off by default, the realistic scene loads with air on and no
// warning, the study's 1 g ring in air warns that it floats, and bad values fail at their line.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/scene/scene_loader.h"

namespace ringtoss {
namespace {

const std::string kScenes = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/";

std::string DefaultSceneText() {
  std::string text;
  const LoadedScene check = LoadSceneFile(kScenes + "ring_toss.yaml");  // it exists and loads
  EXPECT_FALSE(check.scene.air.enabled);
  EXPECT_TRUE(check.warnings.empty());
  FILE* file = std::fopen((kScenes + "ring_toss.yaml").c_str(), "r");
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  std::fclose(file);
  return text;
}

int LineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST(AirScene, RealisticSceneHasAirAndNoWarning) {
  const LoadedScene loaded = LoadSceneFile(kScenes + "ring_toss_air.yaml");
  EXPECT_TRUE(loaded.scene.air.enabled);
  EXPECT_DOUBLE_EQ(loaded.scene.air.density_kg_m3, 1.204);
  EXPECT_DOUBLE_EQ(loaded.scene.air.viscosity_Pa_s, 1.81e-5);
  EXPECT_DOUBLE_EQ(loaded.scene.ring.mass_kg, 0.107);
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(AirScene, StudyRingInAirWarnsThatItFloats) {
  const std::string text = DefaultSceneText();
  const int air_line = LineCount(text) + 1;
  const LoadedScene loaded = ParseScene(text + "air:\n  density: 1.204\n", "test.yaml", kScenes);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].rfind("test.yaml:" + std::to_string(air_line) + ": warning: air is on and the thrown ring (0.001 kg) is lighter", 0), 0u)
      << loaded.warnings[0];
}

TEST(AirScene, BadValuesFailAtTheirLine) {
  const std::string text = DefaultSceneText();
  const int line = LineCount(text) + 1;
  const auto expect = [&](const std::string& section, int at, const std::string& part) {
    try {
      ParseScene(text + section, "test.yaml", kScenes);
      FAIL() << "no error for " << section;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.where(), "test.yaml:" + std::to_string(at)) << e.what();
      EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
    }
  };
  expect("air:\n  density: -1\n", line + 1, "air.density must be a finite number in [0, 2000]");
  expect("air:\n  viscosity: .nan\n", line + 1, "air.viscosity must be a finite number");
  expect("air:\n  model: inertia\n", line + 1, "air.model must be ellipsoid");
  expect("air:\n  coefficients:\n    kutta_lift: 12\n", line + 2, "air.coefficients.kutta_lift must be a finite number in [0, 10]");
  expect("air:\n  coefficients:\n    kuta_lift: 1\n", line + 2, "did you mean air.coefficients.kutta_lift?");
  expect("air:\n  densty: 1\n", line + 1, "did you mean air.density?");
}

}  // namespace
}  // namespace ringtoss
