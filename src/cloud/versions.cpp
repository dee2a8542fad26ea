#include "cloud/versions.hpp"

#include <opencv2/core/version.hpp>
#include <pcl/pcl_config.h>

namespace pcavr::cloud {
std::string opencv_version() { return CV_VERSION; }
std::string pcl_version() { return PCL_VERSION_PRETTY; }
}  // namespace pcavr::cloud
