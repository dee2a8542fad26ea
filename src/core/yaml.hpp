#pragma once
// YAML input with messages that name the file, the line and the key path. Built on yaml-cpp; the
// yaml-cpp headers stay in this header's users only through YamlNode.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace pcavr {

class YamlNode {
 public:
  // Reads and parses a file; a missing file or a syntax error throws InputError naming the file
  // (and the line, with yaml-cpp's own message).
  static YamlNode load_file(const std::string& path);
  // Parses text; `name` stands for the file in messages.
  static YamlNode parse(const std::string& text, const std::string& name);

  YamlNode(YAML::Node node, std::string file, std::string key_path);

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_ || node_.IsNull(); }
  bool has(const std::string& key) const;

  // Child of a mapping; throws InputError if missing.
  YamlNode at(const std::string& key) const;
  // Elements of a sequence; throws InputError if this is not a sequence.
  std::vector<YamlNode> items() const;
  // Keys of a mapping in file order; throws InputError if this is not a mapping or a key is not a
  // scalar.
  std::vector<std::string> keys() const;

  // Scalar conversions; a wrong type throws InputError naming file, line, key and the expected type.
  double as_double() const;
  long long as_int() const;
  bool as_bool() const;
  std::string as_string() const;

  // "file:line: key.path" for messages (line is 1-based).
  std::string where() const;
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  const YAML::Node& raw() const { return node_; }

  // Throws InputError: "<where>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string key_path_;
};

// Applies `key.path=value` overrides (from --set) to a parsed document, creating intermediate
// mappings where needed; the value is parsed as YAML (so `3`, `true`, `[1,2,3]` keep their types).
// A malformed override throws InputError naming it.
void apply_override(YAML::Node& root, const std::string& assignment);

}  // namespace pcavr
