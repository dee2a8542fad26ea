// The example master (scripts/udp_master.py) and the C++ side speak the same wire format: each
// re-encodes what the other encoded to the same bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "teleop/wire_format.hpp"

namespace pcavr::teleop::wire {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

TEST(WireFormatPython, ThePythonMasterAndTheCppSideAgreeByteForByte) {
  const fs::path dir = fs::temp_directory_path() / ("pcavr_wire_py_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  FeedbackMsg fb;
  fb.t_s = 3.25;
  fb.ree_base_m = Vec3(0.1, -0.2, 0.3);
  fb.f_wrist_base_N = Vec3(1.5, 0, -2);
  fb.contact.onsets = 2;
  fb.contact.z0_m = -0.01;
  fb.contact.in_contact = true;
  fb.contact.theta_hat = Vec3(0.1, 2, 300);
  fb.contact.f_env_base_N = Vec3(0, 0, 1.25);
  fb.energy_in_J = 0.5;
  fb.wave_v = Vec3(-1, 0, 1);
  write_bytes(dir / "feedback.bin", encode(fb, 77));
  CommandMsg cmd;
  cmd.t_s = 1.5;
  cmd.proxy_base_m = Vec3(0.15, -0.35, 0.1);
  cmd.hip_base_m = Vec3(0.16, -0.36, 0.11);
  write_bytes(dir / "command.bin", encode(cmd, 12));
  // Python: decode both, re-encode both.
  const std::string script =
      "import sys; sys.path.insert(0, 'scripts'); import udp_master as u; d = sys.argv[1]\n"
      "seq, fb = u.decode_feedback(open(d + '/feedback.bin', 'rb').read()); assert seq == 77, fb\n"
      "open(d + '/feedback_py.bin', 'wb').write(u.encode_feedback(seq, fb))\n"
      "seq, c = u.decode_command(open(d + '/command.bin', 'rb').read()); assert seq == 12, c\n"
      "open(d + '/command_py.bin', 'wb').write(u.encode_command(seq, c['t_s'], c['proxy_base_m'], c['hip_base_m'],"
      " c['energy_in_J'], c['wave_u']))\n";
  std::ofstream(dir / "check.py") << script;
  const std::string cmdline = "/usr/bin/python3 " + (dir / "check.py").string() + " " + dir.string();
  ASSERT_EQ(std::system(cmdline.c_str()), 0) << cmdline;
  EXPECT_EQ(read_bytes(dir / "feedback_py.bin"), read_bytes(dir / "feedback.bin"));
  EXPECT_EQ(read_bytes(dir / "command_py.bin"), read_bytes(dir / "command.bin"));
  const auto again = read_bytes(dir / "feedback_py.bin");
  EXPECT_TRUE(decode_feedback(again.data(), again.size()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pcavr::teleop::wire
