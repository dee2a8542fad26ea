#include "core/yaml.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace pcavr {

namespace {

std::string join_key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

YamlNode YamlNode::load_file(const std::string& path) {
  std::error_code ec;  // a path the OS refuses (too long, ...) is not found, not an exception
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a YAML file");
  try {
    return YamlNode(YAML::LoadFile(path), path, "");
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read YAML: " + e.msg);
  }
}

YamlNode YamlNode::parse(const std::string& text, const std::string& name) {
  try {
    return YamlNode(YAML::Load(text), name, "");
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YamlNode YamlNode::at(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping with key '" + key + "'");
  YAML::Node child = node_[key];
  if (!child) fail("missing required key '" + join_key(key_path_, key) + "'");
  return YamlNode(child, file_, join_key(key_path_, key));
}

std::vector<YamlNode> YamlNode::items() const {
  if (!node_.IsSequence()) fail("expected a sequence");
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], file_, key_path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    // A sequence or mapping as a key (`? [a, b]`, `{a: 1}: x`) names nothing a reader knows.
    if (kv.first.IsSequence() || kv.first.IsMap())
      YamlNode(kv.first, file_, key_path_).fail("expected plain keys, got a " + std::string(kv.first.IsMap() ? "mapping" : "sequence") + " as a key");
    out.push_back(kv.first.as<std::string>());
  }
  return out;
}

double YamlNode::as_double() const {
  try {
    if (node_.IsScalar()) return node_.as<double>();
  } catch (const YAML::Exception&) {
  }
  fail("expected a number, got '" + (node_.IsScalar() ? node_.Scalar() : std::string("non-scalar")) + "'");
}

long long YamlNode::as_int() const {
  try {
    if (node_.IsScalar()) return node_.as<long long>();
  } catch (const YAML::Exception&) {
  }
  fail("expected an integer, got '" + (node_.IsScalar() ? node_.Scalar() : std::string("non-scalar")) + "'");
}

bool YamlNode::as_bool() const {
  try {
    if (node_.IsScalar()) return node_.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail("expected true or false, got '" + (node_.IsScalar() ? node_.Scalar() : std::string("non-scalar")) + "'");
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::string YamlNode::where() const {
  std::string out = file_;
  if (node_ && node_.Mark().line >= 0) out += ":" + std::to_string(node_.Mark().line + 1);
  if (!key_path_.empty()) out += ": " + key_path_;
  return out;
}

void YamlNode::fail(const std::string& what) const { throw InputError(where() + ": " + what); }

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + assignment + ": value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // yaml-cpp nodes are handles: walk with copies, and assign through the last handle.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i].empty()) throw InputError("--set " + assignment + ": empty key in '" + path + "'");
    YAML::Node next = chain.back()[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    } else if (!next.IsMap()) {
      throw InputError("--set " + assignment + ": '" + parts[i] + "' is not a mapping");
    }
    chain.push_back(next);
  }
  if (parts.back().empty()) throw InputError("--set " + assignment + ": empty key in '" + path + "'");
  chain.back()[parts.back()] = value;
}

}  // namespace pcavr
