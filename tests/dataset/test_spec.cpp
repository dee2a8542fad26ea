// Dataset specs: the shipped example loads, bad specs are InputErrors naming the file and the
// key, and an episode's plan depends only on the spec and its index.
#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "dataset/spec.hpp"

namespace pcavr::dataset {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_dataset_spec(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kBase = "environments: {I: {environment: I}}\n";

TEST(DatasetSpec, ExampleLoadsWithItsTasksEnvironmentsAndRanges) {
  const DatasetSpec s = load_dataset_spec("config/dataset/example.yaml");
  EXPECT_EQ(s.episodes, 100);
  ASSERT_TRUE(s.tasks.reach && s.tasks.free);
  EXPECT_EQ(s.tasks.reach->targets.size(), 3u);
  ASSERT_EQ(s.environments.size(), 3u);
  EXPECT_EQ(s.environments[2].name, "PFF");
  EXPECT_EQ(s.record.decimation, 10);
  EXPECT_DOUBLE_EQ(s.randomize.obstacle_offset_m.max, 0.03);
  EXPECT_FALSE(s.record.camera.enabled);
}

TEST(DatasetSpec, OverridesAreAppliedAndPartOfTheText) {
  const DatasetSpec a = load_dataset_spec("config/dataset/example.yaml");
  const DatasetSpec b = load_dataset_spec("config/dataset/example.yaml", {"episodes=7", "record.camera.enabled=true"});
  EXPECT_EQ(b.episodes, 7);
  EXPECT_TRUE(b.record.camera.enabled);
  EXPECT_NE(spec_hash(a), spec_hash(b));
  EXPECT_EQ(spec_hash(a), spec_hash(load_dataset_spec("config/dataset/example.yaml")));
}

TEST(DatasetSpec, UnknownKeyNamesFileAndKey) {
  const std::string e = error_of(std::string(kBase) + "randomize: {obstacle_colour: 3}\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacle_colour"), std::string::npos) << e;
}

TEST(DatasetSpec, RangeWithMinAboveMaxNamesTheKey) {
  const std::string e = error_of(std::string(kBase) + "randomize:\n  target_offset_m: {min: 0.05, max: -0.05}\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("target_offset_m"), std::string::npos) << e;
  EXPECT_NE(e.find("min <= max"), std::string::npos) << e;
}

TEST(DatasetSpec, MissingReplayDirectoryNamesTheKey) {
  const std::string e = error_of(std::string(kBase) + "operators: {replay_dir: /nonexistent/hip_csvs}\n");
  EXPECT_NE(e.find("operators.replay_dir"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/hip_csvs"), std::string::npos) << e;
}

TEST(DatasetSpec, OtherBadValuesAreRejected) {
  EXPECT_NE(error_of("environments: {}\n").find("environments"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "operators: {profiles: [expert]}\n").find("expert"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "randomize: {obstacle_count: {min: 1, max: 4}}\n").find("obstacle_count"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "randomize: {table_saturation: {min: 0, max: 0.9}}\n").find("table_saturation"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "record: {decimation: 0}\n").find("decimation"), std::string::npos);
}

// The capsule probability and the plate's place: bad values name the key (and say why).
TEST(DatasetSpec, BadCapsuleProbabilityAndPlateOffsetNameTheKey) {
  const std::string p = error_of(std::string(kBase) + "randomize: {capsule_probability: 1.5}\n");
  EXPECT_NE(p.find("bad.yaml"), std::string::npos) << p;
  EXPECT_NE(p.find("capsule_probability"), std::string::npos) << p;
  const std::string order = error_of(std::string(kBase) + "randomize: {plate_offset_m: {min: 0.02, max: -0.02}}\n");
  EXPECT_NE(order.find("randomize.plate_offset_m"), std::string::npos) << order;
  EXPECT_NE(order.find("min <= max"), std::string::npos) << order;
  const std::string far = error_of(std::string(kBase) + "randomize: {plate_offset_m: {min: -0.3, max: 0.1}}\n");
  EXPECT_NE(far.find("randomize.plate_offset_m"), std::string::npos) << far;
  EXPECT_NE(far.find("on the table"), std::string::npos) << far;
  const DatasetSpec d = parse_dataset_spec(kBase, "good.yaml");
  EXPECT_EQ(d.randomize.capsule_probability, 0.0);  // off by default: no draw
  EXPECT_EQ(d.randomize.plate_offset_m.min, 0.0);   // not moved by default
  EXPECT_EQ(d.randomize.plate_offset_m.max, 0.0);
}

TEST(DatasetSpec, EpisodePlanDependsOnlyOnTheSpecAndTheIndex) {
  const DatasetSpec s = load_dataset_spec("config/dataset/example.yaml");
  const DatasetSpec fewer = load_dataset_spec("config/dataset/example.yaml", {"episodes=13"});
  std::set<std::string> combos;
  std::set<int> seeds;
  for (int i = 0; i < 24; ++i) {
    const EpisodePlan p = plan_episode(s, i);
    const EpisodePlan q = plan_episode(s, i);
    EXPECT_EQ(p.overrides, q.overrides);
    EXPECT_EQ(p.world_seed, q.world_seed);
    if (i < 13) {
      EXPECT_EQ(plan_episode(fewer, i).overrides, p.overrides) << "episode " << i;
    }
    combos.insert(p.task + p.target + p.environment + p.profile);
    seeds.insert(p.seed);
  }
  EXPECT_EQ(combos.size(), 21u);  // 3 reach targets x 3 environments x 2 profiles + the free tour (scripted) x 3 environments
  EXPECT_EQ(seeds.size(), 24u);
  EXPECT_EQ(plan_episode(s, 3).task, "free");
  EXPECT_EQ(plan_episode(s, 4).environment, "II");
  EXPECT_EQ(plan_episode(s, 12).profile, "novice");
}

}  // namespace
}  // namespace pcavr::dataset
