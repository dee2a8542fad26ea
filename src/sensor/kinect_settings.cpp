#include "sensor/kinect_settings.hpp"

#include "core/error.hpp"
#include "core/yaml.hpp"

namespace pcavr::sensor {

KinectSettings load_kinect_settings(const std::string& yaml_path) {
  KinectSettings s;
  config::load_into(YamlNode::load_file(yaml_path), s);
  if (s.noise.min_range_m >= s.noise.max_range_m)
    throw InputError(yaml_path + ": noise.min_range_m must be below noise.max_range_m");
  return s;
}

}  // namespace pcavr::sensor
