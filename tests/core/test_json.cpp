#include <gtest/gtest.h>

#include <cmath>

#include "core/json.hpp"

namespace pcavr {
namespace {

TEST(Json, ObjectsKeepInsertionOrderAndNumbersRoundTrip) {
  Json j = Json::object();
  j["zeta"] = 1;
  j["alpha"] = 0.1;
  j["name"] = "a \"quoted\" name";
  j["flag"] = true;
  Json arr = Json::array();
  arr.push_back(1.5);
  arr.push_back(Json());
  j["list"] = arr;
  EXPECT_EQ(j.dump(0), "{\"zeta\":1,\"alpha\":0.1,\"name\":\"a \\\"quoted\\\" name\",\"flag\":true,\"list\":[1.5,null]}\n");
}

TEST(Json, NonFiniteNumbersBecomeNull) {
  Json j = Json::object();
  j["x"] = std::nan("");
  j["y"] = INFINITY;
  EXPECT_EQ(j.dump(0), "{\"x\":null,\"y\":null}\n");
}

TEST(Json, ShortestRoundTripFormatting) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1e-7), "1e-07");
  EXPECT_EQ(std::stod(format_double(1.0 / 3.0)), 1.0 / 3.0);
}

}  // namespace
}  // namespace pcavr
