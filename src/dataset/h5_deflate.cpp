#include "dataset/h5_deflate.hpp"

#include <isa-l/igzip_lib.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>

namespace pcavr::dataset {

namespace {

std::size_t isal_level1(const void* in, std::size_t n, void* out, std::size_t out_cap) {
  // The level buffer holds igzip's hash table; stateless init clears what it uses, so equal
  // input gives equal bytes whatever the buffer held before (test ZlibDeflate.EqualInput...).
  thread_local std::vector<std::uint8_t> level_buf(ISAL_DEF_LVL1_DEFAULT);
  isal_zstream z;
  isal_deflate_stateless_init(&z);
  z.level = 1;
  z.level_buf = level_buf.data();
  z.level_buf_size = static_cast<std::uint32_t>(level_buf.size());
  z.gzip_flag = IGZIP_ZLIB;
  z.end_of_stream = 1;
  z.flush = NO_FLUSH;
  z.next_in = static_cast<std::uint8_t*>(const_cast<void*>(in));
  z.avail_in = static_cast<std::uint32_t>(n);
  z.next_out = static_cast<std::uint8_t*>(out);
  z.avail_out = static_cast<std::uint32_t>(out_cap);
  if (isal_deflate_stateless(&z) != COMP_OK) return 0;  // STATELESS_OVERFLOW: does not fit
  return z.total_out;
}

}  // namespace

std::size_t zlib_deflate(const void* in, std::size_t n, int level, void* out, std::size_t out_cap) {
  if (level == 1) return isal_level1(in, n, out, out_cap);
  uLongf len = static_cast<uLongf>(out_cap);
  if (compress2(static_cast<Bytef*>(out), &len, static_cast<const Bytef*>(in), static_cast<uLong>(n), level) != Z_OK) return 0;
  return len;
}

void shuffle_bytes(const std::uint8_t* in, std::size_t bytes, std::size_t element_bytes, std::uint8_t* out) {
  const std::size_t n = element_bytes > 1 ? bytes / element_bytes : 0;
  if (n <= 1) {
    std::copy_n(in, bytes, out);
    return;
  }
  // The camera's 2- and 4-byte elements as whole words (loops the compiler vectorises); any other size bytewise.
  if (element_bytes == 2) {
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t w;
      std::memcpy(&w, in + 2 * i, 2);
      out[i] = static_cast<std::uint8_t>(w);
      out[n + i] = static_cast<std::uint8_t>(w >> 8);
    }
  } else if (element_bytes == 4) {
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t w;
      std::memcpy(&w, in + 4 * i, 4);
      out[i] = static_cast<std::uint8_t>(w);
      out[n + i] = static_cast<std::uint8_t>(w >> 8);
      out[2 * n + i] = static_cast<std::uint8_t>(w >> 16);
      out[3 * n + i] = static_cast<std::uint8_t>(w >> 24);
    }
  } else {
    for (std::size_t j = 0; j < element_bytes; ++j) {
      std::uint8_t* o = out + j * n;
      for (std::size_t i = 0; i < n; ++i) o[i] = in[i * element_bytes + j];
    }
  }
  std::copy(in + n * element_bytes, in + bytes, out + n * element_bytes);
}

unsigned shuffle_deflate_chunk(const std::uint8_t* in, std::size_t bytes, std::size_t element_bytes, int level,
                               std::vector<std::uint8_t>& shuffled, std::vector<std::uint8_t>& out) {
  shuffled.resize(bytes);
  shuffle_bytes(in, bytes, element_bytes, shuffled.data());
  out.resize(bytes);  // HDF5's deflate filter gives up when the stream is not smaller
  const std::size_t n = zlib_deflate(shuffled.data(), bytes, level, out.data(), out.size());
  if (n == 0) {
    out.swap(shuffled);
    return 1u << 1;  // filter 1 (deflate, after shuffle) skipped
  }
  out.resize(n);
  return 0;
}

}  // namespace pcavr::dataset
