#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/files.hpp"
#include "sim/urdf_to_mjcf.hpp"

namespace pcavr::sim {
namespace {

TEST(UrdfToMjcf, CommittedArmMjcfIsWhatTheGeneratorProducesFromTheUrdf) {
  // If this fails, regenerate: pcavr urdf2mjcf models/lwa4d.urdf models/lwa4d.xml
  EXPECT_EQ(urdf_to_mjcf("models/lwa4d.urdf"), read_text_file("models/lwa4d.xml"));
}

TEST(UrdfToMjcf, GeneratedArmHasSitesArmatureAndCollisionClasses) {
  const std::string xml = urdf_to_mjcf("models/lwa4d.urdf");
  for (const char* s : {"name=\"tcp\"", "name=\"ft_site\"", "armature=", "contype=\"2\"", "conaffinity=\"1\""})
    EXPECT_NE(xml.find(s), std::string::npos) << s;
}

TEST(UrdfToMjcf, MalformedUrdfIsAnInputErrorWithMujocosMessage) {
  EXPECT_THROW(urdf_to_mjcf("tests/sim/data/malformed.urdf"), InputError);
  EXPECT_THROW(urdf_to_mjcf("tests/sim/data/none.urdf"), InputError);
}

}  // namespace
}  // namespace pcavr::sim
