#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace pcavr::test {
namespace {

TEST(Cli, HelpListsCommandsAndDocumentsExitCodes) {
  const CliResult r = run_pcavr("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("sim"), std::string::npos);
  EXPECT_NE(r.out.find("exit codes"), std::string::npos);
  EXPECT_NE(r.out.find("2  bad input"), std::string::npos);
  EXPECT_NE(r.out.find("4  the physics failed"), std::string::npos);
}

TEST(Cli, SimPrintsStepsSpeedAndCollisions) {
  const CliResult r = run_pcavr("sim scenes/workcell.xml --duration 0.2");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("steps          200"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("simulated s per wall s"), std::string::npos);
  EXPECT_NE(r.out.find("collisions     0 events"), std::string::npos);
}

TEST(Cli, MissingSceneExitsWith2AndNamesTheFile) {
  const CliResult r = run_pcavr("sim scenes/nope.xml --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("scenes/nope.xml"), std::string::npos) << r.out;
}

TEST(Cli, MalformedSceneExitsWith2WithMujocosMessage) {
  const CliResult r = run_pcavr("sim tests/sim/data/malformed_scene.xml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("MuJoCo cannot load the scene"), std::string::npos) << r.out;
}

TEST(Cli, MalformedArmYamlExitsWith2NamingFileAndKey) {
  const CliResult r = run_pcavr("sim scenes/workcell.xml --arm tests/app/data/bad_arm.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bad_arm.yaml:3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kp_tsak_per_s"), std::string::npos) << r.out;
}

TEST(Cli, BadOptionsExitWith2) {
  EXPECT_EQ(run_pcavr("sim scenes/workcell.xml --duration abc").exit_code, 2);
  EXPECT_EQ(run_pcavr("sim scenes/workcell.xml --frobnicate").exit_code, 2);
  EXPECT_EQ(run_pcavr("nosuchcommand").exit_code, 2);
  EXPECT_EQ(run_pcavr("sim scenes/workcell.xml --path tests/app/data/bad_path.csv").exit_code, 2);
}

TEST(Cli, AMuJoCoWarningStopsTheRunWithExitCode4NamingTheWarningAndTheTime) {
  const CliResult r = run_pcavr("run config/scenarios/faults/physics_instability.yaml --out " + ::testing::TempDir() +
                                "/physics_fail --no-plots");
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("mjWARN_BADQACC"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("t = 1 s"), std::string::npos) << r.out;
}

TEST(Cli, AMalformedFaultsBlockExitsWith2NamingFileAndKey) {
  const CliResult r = run_pcavr("run config/scenarios/faults/device_packet_loss.yaml --out " + ::testing::TempDir() +
                                "/bad_faults --no-plots --set 'faults=[{kind: device_packet_loss, start_s: 1, duration_s: -1}]'");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("device_packet_loss.yaml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("faults[0].duration_s"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pcavr::test
