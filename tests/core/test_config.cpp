#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"

namespace pcavr::config {
namespace {

struct Inner {
  double gain_per_s = 2.0;
  template <class V>
  void visit(V& v) {
    v("gain_per_s", gain_per_s, "a gain (1/s)", Range{0.0, 10.0});
  }
};

struct Settings {
  double radius_m = 0.01;
  int steps = 5;
  bool enabled = true;
  std::string method = "laff";
  Vec3 offset_m = Vec3::Zero();
  std::vector<double> weights{1.0, 2.0};
  Inner inner;
  template <class V>
  void visit(V& v) {
    v("radius_m", radius_m, "radius (m)", Range{0.0, 1.0});
    v("steps", steps, "count", Range{1, 100});
    v("enabled", enabled, "switch");
    v("method", method, "method", Choices{{"laff", "pff"}});
    v("offset_m", offset_m, "offset (m)");
    v("weights", weights, "weights");
    v("inner", inner, "nested");
  }
};

std::string error_of(const std::string& yaml) {
  Settings s;
  try {
    load_into(YamlNode::parse(yaml, "test.yaml"), s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, LoadsEveryFieldTypeAndKeepsDefaultsForAbsentKeys) {
  Settings s;
  load_into(YamlNode::parse("radius_m: 0.05\nsteps: 7\nmethod: pff\noffset_m: [1, 2, 3]\ninner: {gain_per_s: 4}\n", "t.yaml"), s);
  EXPECT_EQ(s.radius_m, 0.05);
  EXPECT_EQ(s.steps, 7);
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.method, "pff");
  EXPECT_EQ(s.offset_m, Vec3(1, 2, 3));
  EXPECT_EQ(s.weights, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(s.inner.gain_per_s, 4.0);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const std::string msg = error_of("radius_m: 0.05\nradiuss: 2\n");
  EXPECT_NE(msg.find("test.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'radiuss'"), std::string::npos) << msg;
}

TEST(Config, UnknownNestedKeyNamesItsPath) {
  const std::string msg = error_of("inner:\n  gain: 3\n");
  EXPECT_NE(msg.find("inner.gain"), std::string::npos) << msg;
}

TEST(Config, OutOfRangeValueSaysWhatWasExpected) {
  const std::string msg = error_of("radius_m: 2.5\n");
  EXPECT_NE(msg.find("radius_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected [0, 1]"), std::string::npos) << msg;
}

TEST(Config, WrongTypesAreErrors) {
  EXPECT_NE(error_of("radius_m: abc\n").find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("steps: 2.5\n").find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of("enabled: maybe\n").find("expected true or false"), std::string::npos);
  EXPECT_NE(error_of("offset_m: [1, 2]\n").find("3 numbers"), std::string::npos);
  EXPECT_NE(error_of("method: rrt\n").find("not one of: laff, pff"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]\n").find("mapping"), std::string::npos);
}

TEST(Config, NanIsOutOfEveryRange) { EXPECT_NE(error_of("radius_m: .nan\n").find("out of range"), std::string::npos); }

TEST(Config, MalformedYamlNamesTheLine) {
  const std::string msg = error_of("radius_m: 0.1\nsteps: [1, 2\n");
  EXPECT_NE(msg.find("test.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
}

TEST(Config, MissingFileIsAnInputErrorNamingIt) {
  try {
    YamlNode::load_file("config/does_not_exist.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("config/does_not_exist.yaml: file not found"), std::string::npos);
  }
}

TEST(Config, OverridesSetNestedValuesWithTheirYamlTypes) {
  YamlNode doc = YamlNode::parse("radius_m: 0.05\n", "t.yaml");
  YAML::Node root = doc.raw();
  apply_override(root, "inner.gain_per_s=7");
  apply_override(root, "offset_m=[0.1, 0.2, 0.3]");
  Settings s;
  load_into(YamlNode(root, "t.yaml", ""), s);
  EXPECT_EQ(s.inner.gain_per_s, 7.0);
  EXPECT_EQ(s.offset_m, Vec3(0.1, 0.2, 0.3));
  EXPECT_THROW(apply_override(root, "novalue"), InputError);
  EXPECT_THROW(apply_override(root, "radius_m.x=1"), InputError);
}

TEST(Config, WriterEmitsEveryFieldAndReloadsToTheSameSettings) {
  Settings a;
  a.radius_m = 0.125;
  a.method = "pff";
  a.inner.gain_per_s = 3.5;
  const std::string text = to_yaml(a);
  Settings b;
  load_into(YamlNode::parse(text, "written.yaml"), b);
  EXPECT_EQ(b.radius_m, 0.125);
  EXPECT_EQ(b.method, "pff");
  EXPECT_EQ(b.inner.gain_per_s, 3.5);
  EXPECT_EQ(b.weights, a.weights);
}

// The field types and extras a study file needs: optional blocks, a block that a present key
// starts afresh, named entries in file order, free-form overrides, kept YAML, unsigned seeds.
struct Entry {
  std::string name;
  Assignments overrides;
};

struct Blocks {
  std::optional<Inner> a;
  std::optional<Inner> b;
  template <class V>
  void visit(V& v) {
    v("a", a, "block a");
    v("b", b, "block b");
  }
};

struct Spec {
  std::uint64_t seed = 1;
  Blocks blocks{Inner{}, std::nullopt};  // a on by default
  std::vector<Entry> entries;
  Assignments set;
  YamlText expect;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "seed");
    v("blocks", blocks, "blocks; only those given", Fresh{});
    v("entries", entries, "name to overrides", Keyed{&Entry::name, &Entry::overrides});
    v("set", set, "overrides");
    v("expect", expect, "bounds");
  }
};

std::string spec_error(const std::string& yaml) {
  Spec s;
  try {
    load_into(YamlNode::parse(yaml, "spec.yaml"), s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, OptionalFreshKeyedAssignmentsAndYamlTextFields) {
  Spec d;
  load_into(YamlNode::parse("seed: 3\n", "spec.yaml"), d);
  EXPECT_EQ(d.seed, 3u);
  EXPECT_TRUE(d.blocks.a.has_value()) << "defaults kept when the key is absent";
  EXPECT_FALSE(d.blocks.b.has_value());

  Spec s;
  load_into(YamlNode::parse("blocks: {b: {gain_per_s: 4}}\n"
                            "entries:\n  II: {x: 1, y: {z: [1, 2]}}\n  I: {}\n"
                            "set: {a.b: c}\n"
                            "expect: {m: {max: 1}}\n",
                            "spec.yaml"),
            s);
  EXPECT_FALSE(s.blocks.a.has_value()) << "a present block key starts from the type's defaults";
  ASSERT_TRUE(s.blocks.b.has_value());
  EXPECT_EQ(s.blocks.b->gain_per_s, 4.0);
  ASSERT_EQ(s.entries.size(), 2u);
  EXPECT_EQ(s.entries[0].name, "II") << "file order";
  EXPECT_EQ(s.entries[0].overrides.items, (std::vector<std::string>{"x=1", "y.z=[1, 2]"}));
  EXPECT_EQ(s.entries[1].name, "I");
  EXPECT_TRUE(s.entries[1].overrides.items.empty());
  EXPECT_EQ(s.set.items, (std::vector<std::string>{"a.b=c"}));
  EXPECT_NE(s.expect.yaml.find("max: 1"), std::string::npos) << s.expect.yaml;

  // Written and read back: the same settings.
  Spec r;
  load_into(YamlNode::parse(to_yaml(s), "written.yaml"), r);
  EXPECT_FALSE(r.blocks.a.has_value());
  ASSERT_EQ(r.entries.size(), 2u);
  EXPECT_EQ(r.entries[0].overrides.items, s.entries[0].overrides.items);
  EXPECT_EQ(r.set.items, s.set.items);
  EXPECT_EQ(r.expect.yaml, s.expect.yaml);
}

TEST(Config, NewFieldTypesNameFileLineAndKeyInTheirErrors) {
  const std::string neg = spec_error("blocks: {}\nseed: -1\n");
  EXPECT_NE(neg.find("spec.yaml:2"), std::string::npos) << neg;
  EXPECT_NE(neg.find("seed"), std::string::npos) << neg;
  EXPECT_NE(neg.find(">= 0"), std::string::npos) << neg;
  const std::string entries = spec_error("entries: [I, II]\n");
  EXPECT_NE(entries.find("entries"), std::string::npos) << entries;
  EXPECT_NE(entries.find("expected a mapping"), std::string::npos) << entries;
  const std::string set = spec_error("set: 3\n");
  EXPECT_NE(set.find("spec.yaml:1"), std::string::npos) << set;
  const std::string inner = spec_error("blocks: {b: {gain: 1}}\n");
  EXPECT_NE(inner.find("unknown key 'gain'"), std::string::npos) << inner;
  const std::string expect = spec_error("expect: [1]\n");
  EXPECT_NE(expect.find("expected a mapping"), std::string::npos) << expect;
}

}  // namespace
}  // namespace pcavr::config
