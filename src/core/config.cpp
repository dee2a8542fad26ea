#include "core/config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcavr::config {

void Loader::finish() const {
  if (node_.is_null()) return;
  for (const auto& key : node_.keys()) {
    if (std::find(seen_.begin(), seen_.end(), key) != seen_.end()) continue;
    std::ostringstream known;
    for (std::size_t i = 0; i < seen_.size(); ++i) known << (i ? ", " : "") << seen_[i];
    node_.at(key).fail("unknown key '" + key + "' (known keys: " + known.str() + ")");
  }
}

void Loader::check_range(const YamlNode& n, double value, Range range) {
  if (std::isfinite(value) && value >= range.lo && value <= range.hi) return;
  std::ostringstream msg;
  msg << "value " << value << " out of range, expected [" << range.lo << ", " << range.hi << "]";
  n.fail(msg.str());
}

void Loader::check_choice(const YamlNode& n, const std::string& value, Choices choices) {
  std::ostringstream allowed;
  bool first = true;
  for (auto c : choices.values) {
    if (c == value) return;
    allowed << (first ? "" : ", ") << c;
    first = false;
  }
  n.fail("'" + value + "' is not one of: " + allowed.str());
}

}  // namespace pcavr::config
