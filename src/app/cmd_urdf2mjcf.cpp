// pcavr urdf2mjcf: regenerate the arm's MJCF fragment from its URDF with MuJoCo's compiler.
#include <cstdio>

#include "app/args.hpp"
#include "app/command.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "sim/urdf_to_mjcf.hpp"

namespace pcavr::app {
namespace {

int run_urdf2mjcf(const std::vector<std::string>& argv) {
  const Args args(argv, {});
  if (args.positional().size() != 2) throw InputError("expected ARM.urdf OUT.xml (see pcavr urdf2mjcf --help)");
  const std::string xml = sim::urdf_to_mjcf(args.positional()[0]);
  write_file_atomic(args.positional()[1], xml);
  std::printf("wrote %s\n", args.positional()[1].c_str());
  return 0;
}

PCAVR_COMMAND("urdf2mjcf", "convert the arm URDF into the MJCF fragment the scenes include",
              "usage: pcavr urdf2mjcf ARM.urdf OUT.xml\n\n"
              "Compiles the URDF with MuJoCo and completes it with collision classes, joint armature,\n"
              "geom names and the tcp/ft_site sites. The shipped models/lwa4d.xml is made with\n"
              "  pcavr urdf2mjcf models/lwa4d.urdf models/lwa4d.xml\n"
              "and a test fails if it differs from what this command produces.",
              run_urdf2mjcf);

}  // namespace
}  // namespace pcavr::app
