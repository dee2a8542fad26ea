// Gzip level 1 by ISA-L, chunks written directly: standard zlib streams (zlib inflates them to
// the same bytes), equal input gives equal bytes, HDF5's shuffle, an incompressible chunk stored
// as it is, and gzip datasets that HDF5's own filters read back (level 1 and zlib's levels;
// images, a 1-D array with a partial last chunk, bytes).
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <random>
#include <vector>

#include "dataset/h5.hpp"
#include "dataset/h5_deflate.hpp"

namespace pcavr::dataset {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) {
  return fs::temp_directory_path() / ("pcavr_test_h5_deflate_" + std::to_string(::getpid()) + "_" + name);
}

// A depth-like frame: smooth rows with steps and a little noise.
std::vector<std::uint8_t> image_like(unsigned seed) {
  std::vector<std::uint8_t> v(480 * 640 * 2);
  std::mt19937 g(seed);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>((i % 640) / 16 + (i / 20000) * 7 + (g() % 3));
  return v;
}

std::vector<std::uint8_t> inflate_all(const std::vector<std::uint8_t>& z, std::size_t n) {
  std::vector<std::uint8_t> out(n);
  uLongf len = static_cast<uLongf>(n);
  EXPECT_EQ(uncompress(out.data(), &len, z.data(), static_cast<uLong>(z.size())), Z_OK);
  out.resize(len);
  return out;
}

TEST(ZlibDeflate, Level1IsAStandardZlibStreamThatInflatesToTheInput) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<std::uint8_t> in = image_like(seed);
    std::vector<std::uint8_t> z(in.size());
    const std::size_t n = zlib_deflate(in.data(), in.size(), 1, z.data(), z.size());
    ASSERT_GT(n, 0u);
    EXPECT_LT(n, in.size() / 2);  // it compresses
    z.resize(n);
    EXPECT_EQ(inflate_all(z, in.size()), in);
  }
}

TEST(ZlibDeflate, EqualInputGivesEqualBytesWhateverWasCompressedBefore) {
  const std::vector<std::uint8_t> a = image_like(7), other = image_like(8);
  std::vector<std::uint8_t> z1(a.size()), z2(a.size()), scratch(a.size());
  const std::size_t n1 = zlib_deflate(a.data(), a.size(), 1, z1.data(), z1.size());
  zlib_deflate(other.data(), other.size(), 1, scratch.data(), scratch.size());
  const std::size_t n2 = zlib_deflate(a.data(), a.size(), 1, z2.data(), z2.size());
  ASSERT_EQ(n1, n2);
  z1.resize(n1);
  z2.resize(n2);
  EXPECT_EQ(z1, z2);
}

TEST(ZlibDeflate, OutputThatDoesNotFitGivesZeroAtEveryLevel) {
  std::vector<std::uint8_t> noise(100000);
  std::mt19937 g(3);
  for (auto& b : noise) b = static_cast<std::uint8_t>(g());
  std::vector<std::uint8_t> out(noise.size());
  for (int level : {1, 4, 9}) EXPECT_EQ(zlib_deflate(noise.data(), noise.size(), level, out.data(), out.size()), 0u) << level;
}

TEST(ZlibDeflate, ZlibLevelsAreZlibsOwnBytes) {
  const std::vector<std::uint8_t> in = image_like(4);
  std::vector<std::uint8_t> ours(in.size()), theirs(compressBound(static_cast<uLong>(in.size())));
  const std::size_t n = zlib_deflate(in.data(), in.size(), 4, ours.data(), ours.size());
  uLongf len = static_cast<uLongf>(theirs.size());
  ASSERT_EQ(compress2(theirs.data(), &len, in.data(), static_cast<uLong>(in.size()), 4), Z_OK);
  ours.resize(n);
  theirs.resize(len);
  EXPECT_EQ(ours, theirs);
}

TEST(ShuffleBytes, IsHdf5sByteTransposeWithTheRemainderLast) {
  const std::vector<std::uint8_t> in{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};  // 2 elements of 4 bytes + 3
  std::vector<std::uint8_t> out(in.size());
  shuffle_bytes(in.data(), in.size(), 4, out.data());
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0, 4, 1, 5, 2, 6, 3, 7, 8, 9, 10}));
  shuffle_bytes(in.data(), in.size(), 1, out.data());
  EXPECT_EQ(out, in);
  // Every element size against the definition (the 2- and 4-byte paths are word loops).
  std::vector<std::uint8_t> big(1003);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 37 + i / 7);
  for (std::size_t es : {2u, 3u, 4u, 8u}) {
    std::vector<std::uint8_t> got(big.size()), want(big.size());
    const std::size_t n = big.size() / es;
    for (std::size_t j = 0; j < es; ++j)
      for (std::size_t i = 0; i < n; ++i) want[j * n + i] = big[i * es + j];
    std::copy(big.begin() + static_cast<std::ptrdiff_t>(n * es), big.end(), want.begin() + static_cast<std::ptrdiff_t>(n * es));
    shuffle_bytes(big.data(), big.size(), es, got.data());
    EXPECT_EQ(got, want) << es;
  }
}

TEST(H5File, GzipDatasetsRoundTripAtLevel1AndAtZlibsLevels) {
  // Two smooth depth frames and one of noise (deflate does not shrink it: stored shuffled).
  std::vector<std::uint16_t> v(3 * 480 * 640);
  std::mt19937 g(9);
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = i < 2 * 480 * 640 ? static_cast<std::uint16_t>(800 + (i % 640) / 8 + g() % 4) : static_cast<std::uint16_t>(g());
  std::vector<std::int32_t> labels(100000);  // 65536-element chunks: the second is partial
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<std::int32_t>(i / 1000) - 3;
  std::vector<std::uint8_t> rgb(2 * 48 * 64 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i / 50);
  for (int level : {1, 4}) {
    const fs::path p = tmp("gzip" + std::to_string(level) + ".hdf5");
    {
      H5File f = H5File::create(p.string());
      f.write("depth_mm", H5Type::kU16, v.data(), {3, 480, 640}, level);
      f.write("labels", H5Type::kI32, labels.data(), {labels.size()}, level);
      f.write("rgb", H5Type::kU8, rgb.data(), {2, 48, 64, 3}, level);
    }
    const H5File f = H5File::open_read(p.string());
    const std::vector<double> back = f.read_f64("depth_mm"), lab = f.read_f64("labels"), col = f.read_f64("rgb");
    ASSERT_EQ(back.size(), v.size());
    EXPECT_TRUE(std::equal(back.begin(), back.end(), v.begin())) << level;
    ASSERT_EQ(lab.size(), labels.size());
    EXPECT_TRUE(std::equal(lab.begin(), lab.end(), labels.begin())) << level;
    ASSERT_EQ(col.size(), rgb.size());
    EXPECT_TRUE(std::equal(col.begin(), col.end(), rgb.begin())) << level;
    EXPECT_LT(fs::file_size(p), v.size() * sizeof(std::uint16_t) * 3 / 4) << level;  // the smooth frames shrank
    fs::remove(p);
  }
}

}  // namespace
}  // namespace pcavr::dataset
