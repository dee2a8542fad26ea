#include "dataset/h5_lzf.hpp"

#include <hdf5.h>
#include <lzf.h>

#include <cerrno>
#include <cstdlib>
#include <mutex>

namespace pcavr::dataset {

namespace {

// h5py's lzf_filter.c layout of the filter's values: its filter version, LZF's, the chunk's bytes.
constexpr unsigned kH5pyLzfVersion = 4;

herr_t set_local(hid_t dcpl, hid_t type, hid_t) {
  unsigned flags = 0, values[3] = {0, 0, 0};
  std::size_t n = 3;
  if (H5Pget_filter_by_id2(dcpl, kLzfFilterId, &flags, &n, values, 0, nullptr, nullptr) < 0) return -1;
  hsize_t chunk[32];
  const int rank = H5Pget_chunk(dcpl, 32, chunk);
  if (rank < 0) return -1;
  std::size_t bytes = H5Tget_size(type);
  for (int i = 0; i < rank; ++i) bytes *= chunk[i];
  values[0] = kH5pyLzfVersion;
  values[1] = LZF_VERSION;
  values[2] = static_cast<unsigned>(bytes);
  return H5Pmodify_filter(dcpl, kLzfFilterId, flags, 3, values);
}

std::size_t filter(unsigned flags, std::size_t n_values, const unsigned values[], std::size_t nbytes, std::size_t* buf_size,
                   void** buf) {
  if (!(flags & H5Z_FLAG_REVERSE)) {
    // Out no larger than in: a chunk that does not shrink is stored as it is (the filter is optional).
    void* out = std::malloc(nbytes);
    if (!out) return 0;
    const unsigned n = lzf_compress(*buf, static_cast<unsigned>(nbytes), out, static_cast<unsigned>(nbytes));
    if (n == 0) {
      std::free(out);
      return 0;
    }
    std::free(*buf);
    *buf = out;
    *buf_size = nbytes;
    return n;
  }
  std::size_t size = n_values >= 3 && values[2] > 0 ? values[2] : *buf_size;
  for (;;) {
    void* out = std::malloc(size);
    if (!out) return 0;
    const unsigned n = lzf_decompress(*buf, static_cast<unsigned>(nbytes), out, static_cast<unsigned>(size));
    if (n > 0) {
      std::free(*buf);
      *buf = out;
      *buf_size = size;
      return n;
    }
    std::free(out);
    if (errno != E2BIG) return 0;
    size *= 2;
  }
}

}  // namespace

void register_lzf_filter() {
  static std::once_flag once;
  std::call_once(once, [] {
    static const H5Z_class2_t cls{H5Z_CLASS_T_VERS, kLzfFilterId, 1, 1, "lzf", nullptr, set_local, filter};
    H5Zregister(&cls);
  });
}

}  // namespace pcavr::dataset
