// The command line's `--set key.path=value` path: the input's lines as the arguments of a
// subcommand (app/args: --set, --shard, numbers), each --set applied to the shipped haptics
// settings (core/yaml apply_override) and the result read and checked as settings are.
#include <sstream>
#include <vector>

#include "app/args.hpp"
#include "core/files.hpp"
#include "core/yaml.hpp"
#include "fuzz_input.hpp"
#include "haptics/settings.hpp"

namespace {

const YAML::Node& base_settings() {
  static const YAML::Node base = pcavr::YamlNode::load_file(pcavr::resolve_data_path("config/haptics.yaml").string()).raw();
  return base;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pcavr;
  std::vector<std::string> argv;
  std::istringstream lines(fuzz::text_of(data, size));
  for (std::string line; std::getline(lines, line);) argv.push_back(line);
  return fuzz::expect_input_error_only([&] {
    const app::Args args(argv, {{"set", true, true}, {"shard", true}, {"duration", true}, {"seed", true}, {"quiet", false}});
    args.number("duration", 0.0);
    args.integer("seed", 1);
    if (args.has("shard")) {
      int k = 0, n = 0;
      app::parse_shard(args.value("shard"), k, n);
    }
    YAML::Node root = YAML::Clone(base_settings());
    for (const auto& s : args.values("set")) apply_override(root, s);
    haptics::HapticsSettings h;
    config::load_into(YamlNode(root, "--set", ""), h);
    haptics::validate(h, "--set");
  });
}
