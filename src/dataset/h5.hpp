#pragma once
// A small HDF5 file wrapper (Debian's libhdf5, C API) so that no other header includes hdf5.h.
// Objects are created without modification times, so the same content gives the same bytes.
// Datasets are chunked along the first axis and gzip- (or LZF-) compressed (with the shuffle filter).
// Every failure throws RuntimeError (writing) or InputError (reading) naming the file and object.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcavr::dataset {

enum class H5Type { kF64, kF32, kU8, kU16, kU32, kI8, kI16, kI32, kI64 };

// The compression of a chunked dataset (after the shuffle filter): deflate at a level, or h5py's
// LZF (h5_lzf.hpp; the level only says whether to compress).
enum class H5Codec { kGzip, kLzf };

class H5File {
 public:
  static H5File create(const std::string& path);      // truncates
  static H5File open_read(const std::string& path);   // InputError when not an HDF5 file
  H5File(H5File&&) noexcept;
  H5File& operator=(H5File&&) noexcept;
  ~H5File();

  void close();
  const std::string& path() const { return path_; }

  // Writing. `dims` is the shape (row-major), data holds product(dims) elements of `type`.
  void group(const std::string& name);
  void write(const std::string& name, H5Type type, const void* data, const std::vector<std::size_t>& dims, int gzip = 4,
             H5Codec codec = H5Codec::kGzip);
  void write(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& dims, int gzip = 4) {
    write(name, H5Type::kF64, data.data(), dims, gzip);
  }
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, long long value);
  // A link `name` to object `target` in the file `file` (relative to this file's folder).
  void link_external(const std::string& name, const std::string& file, const std::string& target);

  // Reading.
  bool exists(const std::string& name) const;
  std::vector<std::string> children(const std::string& group) const;  // in name order
  bool is_group(const std::string& name) const;
  std::vector<std::size_t> dims(const std::string& dataset) const;
  std::string dtype(const std::string& dataset) const;  // float64, float32, uint8, uint16, int8, int32, int64
  std::vector<double> read_f64(const std::string& dataset) const;  // any numeric type, converted
  std::vector<std::string> attr_names(const std::string& object) const;
  bool has_attr(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  double attr_double(const std::string& object, const std::string& name) const;

 private:
  H5File(long long id, std::string path) : id_(id), path_(std::move(path)) {}
  long long id_ = -1;
  std::string path_;
};

}  // namespace pcavr::dataset
