#include <gtest/gtest.h>

#include "core/error.hpp"
#include "teleop/expect.hpp"

namespace pcavr::teleop {
namespace {

const std::map<std::string, double> kMetrics = {{"reached", 1}, {"collisions", 2}, {"time_to_target_s", 4.5}};

TEST(Expect, BoundsAndLiteralsPassAndFail) {
  const auto lines = check_expectations("reached: true\ncollisions: {max: 1}\ntime_to_target_s: {min: 1, max: 5}\n",
                                        kMetrics, "s.yaml");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(lines[0].pass);
  EXPECT_FALSE(lines[1].pass);
  EXPECT_EQ(lines[1].measured, "2");
  EXPECT_EQ(lines[1].bound, "<= 1");
  EXPECT_TRUE(lines[2].pass);
}

TEST(Expect, UnreachedTimeFailsEveryBound) {
  const auto lines = check_expectations("time_to_target_s: {max: 100}\n", {{"time_to_target_s", -1}}, "s.yaml");
  EXPECT_FALSE(lines[0].pass);
}

TEST(Expect, UnknownMetricOrBoundIsAnInputError) {
  EXPECT_THROW(check_expectations("colisions: 0\n", kMetrics, "s.yaml"), InputError);
  EXPECT_THROW(check_expectations("collisions: {below: 3}\n", kMetrics, "s.yaml"), InputError);
}

TEST(Expect, JunitMarksFailuresWithTheirLines) {
  ScenarioCheck ok{"a", "a.yaml", 1.0, {{"reached", true, "true", "== true"}}, ""};
  ScenarioCheck bad{"b", "b.yaml", 2.0, {{"collisions", false, "3", "<= 0"}}, ""};
  const std::string xml = junit_xml({ok, bad});
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("collisions = 3, expected &lt;= 0"), std::string::npos) << xml;
}

}  // namespace
}  // namespace pcavr::teleop
