// The HDF5 wrapper: datasets of every type round-trip with their shapes, attributes of every
// kind, external links resolve (attributes too), and the same content gives the same bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "dataset/h5.hpp"

namespace pcavr::dataset {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("pcavr_test_h5_" + std::to_string(::getpid()) + "_" + name); }

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_sample(const fs::path& p) {
  H5File f = H5File::create(p.string());
  f.group("data");
  f.group("data/demo_0");
  f.write("data/demo_0/x", std::vector<double>{1, 2, 3, 4, 5, 6}, {3, 2});
  const std::vector<std::uint16_t> d{0, 1000, 65535, 7};
  f.write("data/demo_0/depth_mm", H5Type::kU16, d.data(), {1, 2, 2});
  const std::vector<std::int8_t> flags{0, 1, 1};
  f.write("data/demo_0/flags", H5Type::kI8, flags.data(), {3});
  f.write("data/demo_0/empty", std::vector<double>{}, {0, 4}, 0);
  f.attr("data", "env_args", std::string("{\"env_name\":\"x\"}"));
  f.attr("data/demo_0", "num_samples", 3LL);
  f.attr("data/demo_0", "rate_hz", 100.5);
  f.attr("data/demo_0/x", "unit", std::string("m"));
}

// Two frames of 480 x 640 uint16 depth: a smooth one (LZF shrinks it) and one of random
// values (it does not: the optional filter leaves that chunk as it is).
std::vector<std::uint16_t> lzf_sample() {
  std::vector<std::uint16_t> v(2 * 480 * 640);
  std::mt19937 g(5);
  for (std::size_t i = 0; i < v.size() / 2; ++i) v[i] = static_cast<std::uint16_t>(800 + (i % 640) / 8);
  for (std::size_t i = v.size() / 2; i < v.size(); ++i) v[i] = static_cast<std::uint16_t>(g());
  return v;
}

TEST(H5File, LzfDatasetsRoundTripShrinkWhatCompressesAndGiveTheSameBytes) {
  const std::vector<std::uint16_t> v = lzf_sample();
  const fs::path a = tmp("lzf_a.hdf5"), b = tmp("lzf_b.hdf5");
  for (const fs::path& p : {a, b}) {
    H5File f = H5File::create(p.string());
    f.write("depth_mm", H5Type::kU16, v.data(), {2, 480, 640}, 1, H5Codec::kLzf);
  }
  const H5File f = H5File::open_read(a.string());
  const std::vector<double> back = f.read_f64("depth_mm");
  ASSERT_EQ(back.size(), v.size());
  EXPECT_TRUE(std::equal(back.begin(), back.end(), v.begin()));
  EXPECT_LT(fs::file_size(a), v.size() * sizeof(std::uint16_t) * 3 / 4);  // the smooth frame shrank
  EXPECT_EQ(bytes(a), bytes(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(H5File, DatasetsAndAttributesRoundTrip) {
  const fs::path p = tmp("rt.hdf5");
  write_sample(p);
  const H5File f = H5File::open_read(p.string());
  EXPECT_TRUE(f.is_group("data/demo_0"));
  EXPECT_FALSE(f.exists("data/demo_1/x"));
  EXPECT_EQ(f.children("data/demo_0"), (std::vector<std::string>{"depth_mm", "empty", "flags", "x"}));
  EXPECT_EQ(f.dims("data/demo_0/x"), (std::vector<std::size_t>{3, 2}));
  EXPECT_EQ(f.dtype("data/demo_0/x"), "float64");
  EXPECT_EQ(f.dtype("data/demo_0/depth_mm"), "uint16");
  EXPECT_EQ(f.dtype("data/demo_0/flags"), "int8");
  EXPECT_EQ(f.read_f64("data/demo_0/x"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(f.read_f64("data/demo_0/depth_mm"), (std::vector<double>{0, 1000, 65535, 7}));
  EXPECT_EQ(f.dims("data/demo_0/empty"), (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(f.attr_string("data", "env_args"), "{\"env_name\":\"x\"}");
  EXPECT_DOUBLE_EQ(f.attr_double("data/demo_0", "num_samples"), 3.0);
  EXPECT_DOUBLE_EQ(f.attr_double("data/demo_0", "rate_hz"), 100.5);
  EXPECT_EQ(f.attr_string("data/demo_0/x", "unit"), "m");
  EXPECT_EQ(f.attr_names("data/demo_0"), (std::vector<std::string>{"num_samples", "rate_hz"}));
  EXPECT_THROW(f.attr_string("data/demo_0", "missing"), InputError);
  fs::remove(p);
}

TEST(H5File, SameContentGivesSameBytes) {
  const fs::path a = tmp("a.hdf5"), b = tmp("b.hdf5");
  write_sample(a);
  write_sample(b);
  EXPECT_EQ(bytes(a), bytes(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(H5File, ExternalLinksResolveDatasetsAndAttributes) {
  const fs::path dir = tmp("links");
  fs::create_directories(dir / "episodes");
  write_sample(dir / "episodes" / "e0.hdf5");
  {
    H5File idx = H5File::create((dir / "index.hdf5").string());
    idx.group("data");
    idx.link_external("data/demo_0", "episodes/e0.hdf5", "data/demo_0");
  }
  const H5File f = H5File::open_read((dir / "index.hdf5").string());
  EXPECT_EQ(f.read_f64("data/demo_0/x")[5], 6.0);
  EXPECT_EQ(f.attr_string("data/demo_0/x", "unit"), "m");  // variable-length string through the link
  fs::remove_all(dir);
}

TEST(H5File, NotAnHdf5FileIsAnInputErrorNamingIt) {
  const fs::path p = tmp("not.hdf5");
  std::ofstream(p) << "plain text\n";
  try {
    H5File::open_read(p.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
  }
  fs::remove(p);
}

}  // namespace
}  // namespace pcavr::dataset
