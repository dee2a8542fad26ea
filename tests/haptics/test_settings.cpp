#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "haptics/engine.hpp"
#include "haptics/settings.hpp"

namespace pcavr::haptics {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("pcavr_haptics_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(HapticsSettings, ShippedDefaultEqualsTheCompiledDefaults) {
  const HapticsSettings loaded = load_haptics_settings("config/haptics.yaml");
  EXPECT_EQ(config::to_yaml(loaded), config::to_yaml(HapticsSettings{}));
}

TEST(HapticsSettings, PaperPresetHoldsTheLiteralValues) {
  const HapticsSettings p = load_haptics_settings("config/haptics_paper.yaml");
  EXPECT_EQ(p.regional.detection_radius_m, 0.001);
  EXPECT_EQ(p.regional.clearance_m, 0.001);
  EXPECT_EQ(p.regional.stiffness_N_per_m, 10.0);
  EXPECT_EQ(p.regional.damping_N_s_per_m, 0.1);
  EXPECT_EQ(p.guidance.influence_radius_m, 0.05);
  EXPECT_EQ(p.guidance.prediction_steps, 5);
  ConstraintModel model(p);  // and it is usable
  EXPECT_EQ(model.guidance(), GuidanceMethod::kLaff);
}

TEST(HapticsSettings, PffPresetDiffersFromTheDefaultOnlyInTheGuidanceMethod) {
  HapticsSettings p = load_haptics_settings("config/haptics_pff.yaml");
  EXPECT_EQ(p.guidance.method, GuidanceMethod::kPff);
  EXPECT_EQ(ConstraintModel(p).guidance(), GuidanceMethod::kPff);
  p.guidance.method = GuidanceMethod::kLaff;
  EXPECT_EQ(config::to_yaml(p), config::to_yaml(HapticsSettings{}));
}

TEST(HapticsSettings, BadFilesAreInputErrorsNamingTheKey) {
  const auto expect_error = [](const std::string& yaml, const std::string& needle) {
    const std::string f = write_temp("bad.yaml", yaml);
    try {
      load_haptics_settings(f);
      ADD_FAILURE() << "no error for " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    std::filesystem::remove(f);
  };
  expect_error("regional:\n  stifness_N_per_m: 5\n", "stifness_N_per_m");
  expect_error("regional:\n  stiffness_N_per_m: -5\n", "stiffness_N_per_m");
  expect_error("guidance:\n  method: potential\n", "method");
  expect_error("guidance:\n  pff_region_weights: [1, 2]\n", "pff_region_weights");
  expect_error("device:\n  peak_force_N: 5\n", "peak_force_N");  // the device preset's, not the engine's
  expect_error("index:\n  backend: flann\n", "backend");
  expect_error("tick_s: .nan\n", "tick_s");
  EXPECT_THROW(load_haptics_settings("config/does_not_exist.yaml"), InputError);
}

}  // namespace
}  // namespace pcavr::haptics
