#include "contact/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace pcavr::contact {
namespace {

const char* kShipped = "config/contact/contact_soft_to_stiff.yaml";

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    load_contact_scenario(kShipped, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ContactScenario, ShippedScenarioLoadsWithItsEvents) {
  const ContactScenario sc = load_contact_scenario(kShipped);
  ASSERT_EQ(sc.events.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.events[0].t_s, 6.0);
  EXPECT_DOUBLE_EQ(sc.events[0].stiffness_N_per_m, 3000.0);
  EXPECT_TRUE(std::isnan(sc.events[0].mass_kg));
  EXPECT_DOUBLE_EQ(sc.plate.stiffness_N_per_m, 300.0);
  EXPECT_DOUBLE_EQ(sc.estimators.ewrls.lambda, sc.estimators.affrls.lambda_max);  // fair baseline
}

TEST(ContactScenario, NegativeMassGivesInputErrorNamingTheKey) {
  const std::string msg = error_of({"plate.mass_kg=-1"});
  EXPECT_NE(msg.find("mass_kg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("contact_soft_to_stiff.yaml"), std::string::npos) << msg;
}

TEST(ContactScenario, NegativeMassInAnEventGivesInputErrorNamingTheKey) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/bad_event.yaml";
  std::ofstream(path) << "events:\n  - {t_s: 1.0, mass_kg: -2}\n";
  try {
    load_contact_scenario(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mass_kg"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad_event.yaml:2"), std::string::npos) << msg;
  }
}

TEST(ContactScenario, WindowBelowTwoGivesInputErrorNamingTheKey) {
  const std::string msg = error_of({"estimators.affrls.window=1"});
  EXPECT_NE(msg.find("window"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected [2,"), std::string::npos) << msg;
}

TEST(ContactScenario, LambdaOutsideZeroOneGivesInputErrorNamingTheKey) {
  for (const char* o : {"estimators.ewrls.lambda=1.2", "estimators.ewrls.lambda=0", "estimators.affrls.lambda_reset=-0.1"}) {
    const std::string msg = error_of({o});
    EXPECT_NE(msg.find("lambda"), std::string::npos) << o << ": " << msg;
  }
}

TEST(ContactScenario, UnknownKeyAndMismatchedMultisineAreInputErrors) {
  EXPECT_NE(error_of({"plate.spring=3"}).find("unknown key 'spring'"), std::string::npos);
  EXPECT_NE(error_of({"motion.amplitudes_m=[0.001]"}).find("same length"), std::string::npos);
  EXPECT_NE(error_of({"estimators.rate_hz=300"}).find("divisor"), std::string::npos);
}

}  // namespace
}  // namespace pcavr::contact
