#pragma once
// Versions of the libraries behind the cloud module, for run metadata.
#include <string>

namespace pcavr::cloud {
std::string opencv_version();
std::string pcl_version();
}  // namespace pcavr::cloud
