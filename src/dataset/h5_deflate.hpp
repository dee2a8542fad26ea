#pragma once
// Chunks for HDF5's shuffle + deflate ("gzip") pipeline, filtered here and written directly
// (H5Dwrite_chunk): level 1 deflated by ISA-L's igzip, the same standard zlib stream any HDF5
// reader inflates with its own filter, the same arrays, about 9x faster than zlib's level 1 on
// the camera's images and no larger (docs/performance.md, "Camera frame"). Other levels are
// zlib's, as in HDF5's own filter. (HDF5 does not let a predefined filter be replaced.)
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcavr::dataset {

// Deflates `in` as a zlib stream at `level` into `out` (capacity `out_cap` bytes): ISA-L for
// level 1, zlib's compress2 otherwise. Returns the stream's length, 0 when it does not fit.
std::size_t zlib_deflate(const void* in, std::size_t n, int level, void* out, std::size_t out_cap);

// HDF5's shuffle filter: byte j of element i goes to j * n + i (n = bytes / element_bytes); a
// remainder of fewer bytes than an element stays at the end.
void shuffle_bytes(const std::uint8_t* in, std::size_t bytes, std::size_t element_bytes, std::uint8_t* out);

// One chunk through shuffle + deflate as HDF5's pipeline would store it. Returns the filter
// mask for H5Dwrite_chunk: 0, or bit 1 set when deflate did not shrink the chunk (HDF5 then
// skips that optional filter and stores the shuffled bytes). `shuffled` is scratch.
unsigned shuffle_deflate_chunk(const std::uint8_t* in, std::size_t bytes, std::size_t element_bytes, int level,
                               std::vector<std::uint8_t>& shuffled, std::vector<std::uint8_t>& out);

}  // namespace pcavr::dataset
