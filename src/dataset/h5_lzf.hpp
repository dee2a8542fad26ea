#pragma once
// h5py's LZF filter (id 32000; h5py reads it without a plugin): about 4x faster than gzip
// level 1 on the camera's images, their chunks 1.4x larger (README, "Datasets").
namespace pcavr::dataset {

inline constexpr int kLzfFilterId = 32000;

// Registers the filter with HDF5 (once per process; further calls do nothing).
void register_lzf_filter();

}  // namespace pcavr::dataset
