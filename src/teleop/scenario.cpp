#include "teleop/scenario.hpp"

#include <filesystem>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/yaml.hpp"

namespace pcavr::teleop {

namespace {

// Deep merge of `over` onto `base` (mappings merge key by key; anything else replaces).
YAML::Node merged(const YAML::Node& base, const YamlNode& over) {
  if (!over.is_map() || !base.IsMap()) return YAML::Clone(over.raw());
  YAML::Node out = YAML::Clone(base);
  const std::vector<std::string> keys = over.keys();  // rejects keys that are not plain scalars
  std::size_t i = 0;
  for (const auto& kv : over.raw()) {
    const std::string& key = keys[i++];
    const YamlNode child(kv.second, over.file(), over.key_path() + "." + key);
    out[key] = out[key] ? merged(out[key], child) : YAML::Clone(kv.second);
  }
  return out;
}

// `extends: base.yaml` (relative to the file): the base scenario with this file's keys merged
// over it, bases of bases included (at most 8 deep, so a cycle is an error, not a hang). An
// expect: block is the file's own: a derived scenario that states bounds replaces the base's.
YAML::Node extended(const YamlNode& doc, const std::string& path, int depth) {
  const YamlNode ext = doc.at("extends");
  if (depth >= 8) ext.fail("more than 8 nested extends: (a cycle?)");
  const std::filesystem::path base = std::filesystem::path(path).parent_path() / ext.as_string();
  std::error_code ec;
  if (!std::filesystem::exists(base, ec)) ext.fail("no scenario file '" + base.string() + "' to extend");
  YamlNode base_doc = YamlNode::load_file(base.string());
  if (!base_doc.is_map()) base_doc.fail("expected a scenario mapping");
  YAML::Node base_root = base_doc.has("extends") ? extended(base_doc, base.string(), depth + 1) : base_doc.raw();
  YAML::Node own = YAML::Clone(doc.raw());
  own.remove("extends");
  if (std::as_const(own)["expect"]) {
    base_root.remove("expect");
    base_root.remove("expect_kinect");
  }
  return merged(base_root, YamlNode(own, path, ""));
}


Scenario scenario_from(const YamlNode& doc, const std::vector<std::string>& overrides) {
  const std::string& path = doc.file();
  if (!doc.is_map()) doc.fail("expected a scenario mapping");
  // Overrides edit the parsed tree in place (a clone would lose the line numbers).
  YAML::Node root = doc.raw();
  if (doc.has("extends")) root = extended(doc, path, 0);
  for (const auto& o : overrides) apply_override(root, o);
  const YamlNode node(root, path, "");

  Scenario sc;
  sc.file = path;
  sc.name = std::filesystem::path(path).stem().string();

  // The two blocks that are not plain settings are read here; the field list reads the rest.
  std::optional<YamlNode> params;
  std::string method;  // overrides the preset's guidance.method when set
  if (node.has("constraints")) {
    const YamlNode c = node.at("constraints");
    if (!c.is_map()) c.fail("expected a mapping with preset, method, params");
    for (const auto& key : c.keys()) {
      if (key == "preset") sc.constraints_preset = c.at(key).as_string();
      else if (key == "method") method = c.at(key).as_string();
      else if (key == "params") params = c.at(key);
      else c.at(key).fail("unknown key '" + key + "' (known keys: preset, method, params)");
    }
  }
  config::load_into(node, sc, {"constraints", "expect", "expect_kinect", "faults"});
  if (node.has("faults"))
    sc.faults = parse_faults(node.at("faults"), sc.cloud.source == CloudSource::kKinect && !sc.cloud.static_cloud);
  // expect: bounds; on the synthetic Kinect, expect_kinect: replaces those it names (a stated
  // Kinect bound beside the scene cloud's, never a loosened scene bound).
  if (node.has("expect")) {
    const YamlNode e = node.at("expect");
    if (!e.is_map()) e.fail("expected a mapping of metric: bound");
    YAML::Node bounds = YAML::Clone(e.raw());
    if (node.has("expect_kinect")) {
      const YamlNode k = node.at("expect_kinect");
      if (!k.is_map()) k.fail("expected a mapping of metric: bound");
      if (sc.cloud.source == CloudSource::kKinect)
        for (const auto& key : k.keys()) bounds[key] = YAML::Clone(k.at(key).raw());
    }
    YAML::Emitter out;
    out << bounds;
    sc.expect_yaml = out.c_str();
  }

  // Constraint parameters: the preset file, with the scenario's params merged over it.
  const std::string preset = resolve_data_path(sc.constraints_preset).string();
  YamlNode preset_doc = YamlNode::load_file(preset);
  YAML::Node hp = params ? merged(preset_doc.raw(), *params) : preset_doc.raw();
  config::load_into(YamlNode(hp, params ? path + " (constraints.params over " + preset + ")" : preset, ""), sc.haptics);
  if (!method.empty() && !config::parse_enum(method, sc.haptics.guidance.method))
    node.at("constraints").at("method").fail("'" + method + "' is not one of: " + config::enum_choices<haptics::GuidanceMethod>());
  haptics::validate(sc.haptics, path);

  if (sc.operator_.kind == OperatorKind::kReplay && sc.operator_.path_file.empty())
    node.at("operator").fail("a replay operator needs path_file");
  if (sc.operator_.kind == OperatorKind::kScripted && sc.operator_.path_file.empty() && sc.operator_.waypoints_m.size() < 1)
    node.at("operator").fail("a scripted operator needs waypoints_m or path_file");
  return sc;
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return scenario_from(YamlNode::load_file(path), overrides);
}

Scenario parse_scenario(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  return scenario_from(YamlNode::parse(text, name), overrides);
}

}  // namespace pcavr::teleop
