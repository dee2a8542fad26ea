#pragma once
// Settings as plain structs with defaults and one field list. A settings struct declares
//
//   template <class V> void visit(V& v) {
//     v("kp_task_per_s", kp_task_per_s, "task-space gain (1/s)", Range{0.0, 1000.0});
//     v("method", method, "which estimator", Choices{"ewrls", "affrls"});
//     v("limits", limits, "nested settings");            // a struct with its own visit()
//     v("task", task, "task kind");                      // an enum with enum_names()
//   }
//
// An enum field is read and written by name: beside the enum, declare its names once and a
// function `enum_names(E)` that ADL finds, e.g.
//
//   enum class Source { kScene, kKinect };
//   inline constexpr config::EnumNames<Source, 2> kSourceNames{{{Source::kScene, "scene"}, {Source::kKinect, "kinect"}}};
//   constexpr const auto& enum_names(Source) { return kSourceNames; }
//
// and the same list loads YAML (unknown keys and out-of-range values are errors naming the file,
// line and key), prints defaults and goes into a run's metadata.
#include <algorithm>
#include <array>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/math.hpp"
#include "core/yaml.hpp"

namespace pcavr::config {

// Closed interval a numeric field must lie in.
struct Range {
  double lo;
  double hi;
};

// Allowed values of a string field.
struct Choices {
  std::initializer_list<std::string_view> values;
};

// The names of an enum's values (see the header comment).
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};
template <class E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

// The name of an enum value (its enum_names() entry).
template <class E>
constexpr std::string_view name_of(E value) {
  for (const auto& e : enum_names(value))
    if (e.value == value) return e.name;
  return "?";
}

// The enum value named `name`; false when no value has that name.
template <class E>
bool parse_enum(std::string_view name, E& value) {
  for (const auto& e : enum_names(E{}))
    if (e.name == name) {
      value = e.value;
      return true;
    }
  return false;
}

// "a, b, c": the names of an enum's values, for messages.
template <class E>
std::string enum_choices() {
  std::string s;
  for (const auto& e : enum_names(E{})) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s;
}

template <class T, class = void>
struct IsSettings : std::false_type {};
template <class T>
struct IsSettings<T, std::void_t<decltype(std::declval<T&>().template visit<int>(std::declval<int&>()))>>
    : std::true_type {};

// Reads a settings struct's fields from a YAML mapping; `finish()` rejects keys no field read.
class Loader {
 public:
  explicit Loader(const YamlNode& node) : node_(node) {
    if (!node_.is_null() && !node_.is_map()) node_.fail("expected a mapping of settings");
  }

  template <class T>
  void operator()(const char* key, T& field, const char* /*doc*/) {
    if (!present(key)) return;
    read(node_.at(key), field);
  }

  template <class T>
  void operator()(const char* key, T& field, const char* doc, Range range) {
    (*this)(key, field, doc);
    if (!present(key)) return;
    check_range(node_.at(key), static_cast<double>(field), range);
  }

  void operator()(const char* key, std::string& field, const char* doc, Choices choices) {
    (*this)(key, field, doc);
    if (!present(key)) return;
    check_choice(node_.at(key), field, choices);
  }

  // Keys handled elsewhere (not by a field): not reported as unknown.
  void ignore(const char* key) { seen_.emplace_back(key); }
  void finish() const;

 private:
  bool present(const char* key) {
    if (std::find(seen_.begin(), seen_.end(), key) == seen_.end()) seen_.emplace_back(key);
    return node_.has(key);
  }
  template <class T>
  static void read(const YamlNode& n, T& field);
  static void check_range(const YamlNode& n, double value, Range range);
  static void check_choice(const YamlNode& n, const std::string& value, Choices choices);

  YamlNode node_;
  std::vector<std::string> seen_;
};

template <class T>
void Loader::read(const YamlNode& n, T& field) {
  if constexpr (std::is_same_v<T, bool>) {
    field = n.as_bool();
  } else if constexpr (std::is_integral_v<T>) {
    field = static_cast<T>(n.as_int());
  } else if constexpr (std::is_floating_point_v<T>) {
    field = n.as_double();
  } else if constexpr (std::is_same_v<T, std::string>) {
    field = n.as_string();
  } else if constexpr (std::is_enum_v<T>) {
    const std::string name = n.as_string();
    if (!parse_enum(name, field)) n.fail("'" + name + "' is not one of: " + enum_choices<T>());
  } else if constexpr (std::is_same_v<T, Vec3>) {
    const auto items = n.items();
    if (items.size() != 3) n.fail("expected a sequence of 3 numbers [x, y, z]");
    for (int i = 0; i < 3; ++i) field[i] = items[i].as_double();
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    field.clear();
    for (const auto& item : n.items()) field.push_back(item.as_double());
  } else if constexpr (std::is_same_v<T, std::vector<Vec3>>) {
    field.clear();
    for (const auto& item : n.items()) {
      Vec3 p;
      read(item, p);
      field.push_back(p);
    }
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    field.clear();
    for (const auto& item : n.items()) field.push_back(item.as_string());
  } else if constexpr (IsSettings<T>::value) {
    Loader inner(n);
    field.visit(inner);
    inner.finish();
  } else {
    static_assert(sizeof(T) == 0, "unsupported settings field type");
  }
}

// Loads `settings` from a YAML mapping, keeping defaults for absent keys.
template <class S>
void load_into(const YamlNode& node, S& settings, std::initializer_list<const char*> handled_elsewhere = {}) {
  Loader loader(node);
  for (const char* k : handled_elsewhere) loader.ignore(k);
  settings.visit(loader);
  loader.finish();
}

// Writes a settings struct into a YAML emitter as a mapping (for metadata and printing).
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}
  template <class T>
  void operator()(const char* key, const T& field, const char* /*doc*/) {
    out_ << YAML::Key << key << YAML::Value;
    write(field);
  }
  template <class T, class Extra>
  void operator()(const char* key, const T& field, const char* doc, const Extra&) {
    (*this)(key, field, doc);
  }

 private:
  template <class T>
  void write(const T& field) {
    if constexpr (std::is_same_v<T, Vec3>) {
      out_ << YAML::Flow << YAML::BeginSeq << field.x() << field.y() << field.z() << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, std::vector<Vec3>>) {
      out_ << YAML::BeginSeq;
      for (const auto& p : field) write(p);
      out_ << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (const auto& x : field) out_ << x;
      out_ << YAML::EndSeq;
    } else if constexpr (IsSettings<T>::value) {
      out_ << YAML::BeginMap;
      const_cast<T&>(field).visit(*this);
      out_ << YAML::EndMap;
    } else if constexpr (std::is_enum_v<T>) {
      out_ << std::string(name_of(field));
    } else {
      out_ << field;
    }
  }
  YAML::Emitter& out_;
};

template <class S>
std::string to_yaml(const S& settings) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  Writer w(out);
  const_cast<S&>(settings).visit(w);
  out << YAML::EndMap;
  return out.c_str();
}

}  // namespace pcavr::config
