#include "dataset/h5.hpp"

#include <hdf5.h>

#include <algorithm>

#include "core/error.hpp"
#include "dataset/h5_deflate.hpp"
#include "dataset/h5_lzf.hpp"

namespace pcavr::dataset {

namespace {

hid_t native(H5Type t) {
  switch (t) {
    case H5Type::kF64: return H5T_NATIVE_DOUBLE;
    case H5Type::kF32: return H5T_NATIVE_FLOAT;
    case H5Type::kU8: return H5T_NATIVE_UINT8;
    case H5Type::kU16: return H5T_NATIVE_UINT16;
    case H5Type::kU32: return H5T_NATIVE_UINT32;
    case H5Type::kI16: return H5T_NATIVE_INT16;
    case H5Type::kI8: return H5T_NATIVE_INT8;
    case H5Type::kI32: return H5T_NATIVE_INT32;
    case H5Type::kI64: return H5T_NATIVE_INT64;
  }
  return H5T_NATIVE_DOUBLE;
}

hid_t file_type(H5Type t) {
  switch (t) {
    case H5Type::kF64: return H5T_IEEE_F64LE;
    case H5Type::kF32: return H5T_IEEE_F32LE;
    case H5Type::kU8: return H5T_STD_U8LE;
    case H5Type::kU16: return H5T_STD_U16LE;
    case H5Type::kU32: return H5T_STD_U32LE;
    case H5Type::kI16: return H5T_STD_I16LE;
    case H5Type::kI8: return H5T_STD_I8LE;
    case H5Type::kI32: return H5T_STD_I32LE;
    case H5Type::kI64: return H5T_STD_I64LE;
  }
  return H5T_IEEE_F64LE;
}

// Closes an HDF5 id on scope exit.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
  operator hid_t() const { return id; }
};

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

[[noreturn]] void wfail(const std::string& file, const std::string& what) { throw RuntimeError(file + ": HDF5: " + what); }
[[noreturn]] void rfail(const std::string& file, const std::string& what) { throw InputError(file + ": " + what); }

hid_t no_times_plist(hid_t cls) {
  const hid_t p = H5Pcreate(cls);
  H5Pset_obj_track_times(p, 0);
  return p;
}

hid_t string_type() {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

// Level 1: every chunk shuffled and deflated here (ISA-L, h5_deflate.hpp) and written as HDF5's
// pipeline would have stored it. A last, partial chunk is padded with the fill value 0, as HDF5 does.
void write_chunks(hid_t ds, const std::string& path, const std::string& name, const std::uint8_t* data, const std::vector<hsize_t>& dims,
                          const std::vector<hsize_t>& chunk, std::size_t element_bytes) {
  std::size_t row_bytes = element_bytes;
  for (std::size_t i = 1; i < dims.size(); ++i) row_bytes *= dims[i];
  const std::size_t chunk_bytes = row_bytes * chunk[0];
  std::vector<std::uint8_t> padded, shuffled, out;
  std::vector<hsize_t> offset(dims.size(), 0);
  for (hsize_t r0 = 0; r0 < dims[0]; r0 += chunk[0]) {
    const std::size_t rows = static_cast<std::size_t>(std::min<hsize_t>(chunk[0], dims[0] - r0));
    const std::uint8_t* in = data + r0 * row_bytes;
    if (rows < chunk[0]) {
      padded.assign(chunk_bytes, 0);
      std::copy_n(in, rows * row_bytes, padded.data());
      in = padded.data();
    }
    const unsigned mask = shuffle_deflate_chunk(in, chunk_bytes, element_bytes, 1, shuffled, out);
    offset[0] = r0;
    if (H5Dwrite_chunk(ds, H5P_DEFAULT, mask, offset.data(), out.size(), out.data()) < 0)
      wfail(path, "cannot write a chunk of dataset " + name);
  }
}

}  // namespace

H5File H5File::create(const std::string& path) {
  quiet();
  register_lzf_filter();
  Id fcpl{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  if (f < 0) wfail(path, "cannot create the file");
  return H5File(f, path);
}

H5File H5File::open_read(const std::string& path) {
  quiet();
  register_lzf_filter();
  if (H5Fis_hdf5(path.c_str()) <= 0) rfail(path, "not an HDF5 file (or missing)");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) rfail(path, "cannot open the HDF5 file");
  return H5File(f, path);
}

H5File::H5File(H5File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
H5File& H5File::operator=(H5File&& o) noexcept {
  if (this != &o) {
    close();
    id_ = o.id_;
    path_ = std::move(o.path_);
    o.id_ = -1;
  }
  return *this;
}
H5File::~H5File() { close(); }

void H5File::close() {
  if (id_ >= 0) H5Fclose(static_cast<hid_t>(id_));
  id_ = -1;
}

void H5File::group(const std::string& name) {
  Id gcpl{no_times_plist(H5P_GROUP_CREATE), H5Pclose};
  Id g{H5Gcreate2(static_cast<hid_t>(id_), name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose};
  if (g < 0) wfail(path_, "cannot create group " + name);
}

void H5File::write(const std::string& name, H5Type type, const void* data, const std::vector<std::size_t>& dims, int gzip,
                   H5Codec codec) {
  std::vector<hsize_t> d(dims.begin(), dims.end());
  Id space{H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), H5Sclose};
  Id dcpl{no_times_plist(H5P_DATASET_CREATE), H5Pclose};
  std::size_t total = 1;
  for (auto x : dims) total *= x;
  std::vector<hsize_t> chunk(d);
  if (total > 0 && gzip > 0) {
    // Chunks of whole rows (frames), about 256 KiB at most.
    std::size_t row = 1;
    for (std::size_t i = 1; i < d.size(); ++i) row *= d[i];
    const std::size_t bytes = H5Tget_size(native(type));
    chunk[0] = std::clamp<hsize_t>(static_cast<hsize_t>((256u << 10) / std::max<std::size_t>(1, row * bytes)), 1, d[0]);
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl);
    if (codec == H5Codec::kLzf) H5Pset_filter(dcpl, kLzfFilterId, H5Z_FLAG_OPTIONAL, 0, nullptr);
    else H5Pset_deflate(dcpl, static_cast<unsigned>(gzip));
  }
  Id ds{H5Dcreate2(static_cast<hid_t>(id_), name.c_str(), file_type(type), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose};
  if (ds < 0) wfail(path_, "cannot create dataset " + name);
  if (total > 0 && gzip == 1 && codec == H5Codec::kGzip) {
    write_chunks(ds, path_, name, static_cast<const std::uint8_t*>(data), d, chunk, H5Tget_size(native(type)));
    return;
  }
  if (total > 0 && H5Dwrite(ds, native(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) wfail(path_, "cannot write dataset " + name);
}

void H5File::attr(const std::string& object, const std::string& name, const std::string& value) {
  Id t{string_type(), H5Tclose};
  Id space{H5Screate(H5S_SCALAR), H5Sclose};
  Id a{H5Acreate_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
       H5Aclose};
  if (a < 0) wfail(path_, "cannot create attribute " + object + "@" + name);
  const char* p = value.c_str();
  if (H5Awrite(a, t, &p) < 0) wfail(path_, "cannot write attribute " + object + "@" + name);
}

void H5File::attr(const std::string& object, const std::string& name, double value) {
  Id space{H5Screate(H5S_SCALAR), H5Sclose};
  Id a{H5Acreate_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
       H5Aclose};
  if (a < 0 || H5Awrite(a, H5T_NATIVE_DOUBLE, &value) < 0) wfail(path_, "cannot write attribute " + object + "@" + name);
}

void H5File::attr(const std::string& object, const std::string& name, long long value) {
  Id space{H5Screate(H5S_SCALAR), H5Sclose};
  Id a{H5Acreate_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
       H5Aclose};
  if (a < 0 || H5Awrite(a, H5T_NATIVE_LLONG, &value) < 0) wfail(path_, "cannot write attribute " + object + "@" + name);
}

void H5File::link_external(const std::string& name, const std::string& file, const std::string& target) {
  if (H5Lcreate_external(file.c_str(), target.c_str(), static_cast<hid_t>(id_), name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    wfail(path_, "cannot create the external link " + name);
}

bool H5File::exists(const std::string& name) const {
  // Every prefix must exist for H5Lexists to answer.
  std::size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos)
    if (H5Lexists(static_cast<hid_t>(id_), name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(static_cast<hid_t>(id_), name.c_str(), H5P_DEFAULT) > 0;
}

bool H5File::is_group(const std::string& name) const {
  H5O_info_t info;
  if (!exists(name) || H5Oget_info_by_name(static_cast<hid_t>(id_), name.c_str(), &info, H5P_DEFAULT) < 0) return false;
  return info.type == H5O_TYPE_GROUP;
}

std::vector<std::string> H5File::children(const std::string& group) const {
  if (!is_group(group)) rfail(path_, "no group " + group);
  Id g{H5Gopen2(static_cast<hid_t>(id_), group.c_str(), H5P_DEFAULT), H5Gclose};
  H5G_info_t info;
  H5Gget_info(g, &info);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string s(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), static_cast<std::size_t>(n) + 1, H5P_DEFAULT);
    out.push_back(s);
  }
  return out;
}

std::vector<std::size_t> H5File::dims(const std::string& dataset) const {
  if (!exists(dataset)) rfail(path_, "no dataset " + dataset);
  Id ds{H5Dopen2(static_cast<hid_t>(id_), dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds < 0) rfail(path_, dataset + " is not a dataset");
  Id sp{H5Dget_space(ds), H5Sclose};
  const int n = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(0, n)));
  H5Sget_simple_extent_dims(sp, d.data(), nullptr);
  return {d.begin(), d.end()};
}

std::string H5File::dtype(const std::string& dataset) const {
  Id ds{H5Dopen2(static_cast<hid_t>(id_), dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds < 0) rfail(path_, "no dataset " + dataset);
  Id t{H5Dget_type(ds), H5Tclose};
  const std::size_t size = H5Tget_size(t);
  if (H5Tget_class(t) == H5T_FLOAT) return size == 4 ? "float32" : "float64";
  const bool sign = H5Tget_sign(t) == H5T_SGN_2;
  return std::string(sign ? "int" : "uint") + std::to_string(8 * size);
}

std::vector<double> H5File::read_f64(const std::string& dataset) const {
  std::size_t total = 1;
  for (auto x : dims(dataset)) total *= x;
  Id ds{H5Dopen2(static_cast<hid_t>(id_), dataset.c_str(), H5P_DEFAULT), H5Dclose};
  std::vector<double> out(total);
  if (total > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) rfail(path_, "cannot read " + dataset);
  return out;
}

std::vector<std::string> H5File::attr_names(const std::string& object) const {
  H5O_info_t info;
  if (H5Oget_info_by_name(static_cast<hid_t>(id_), object.c_str(), &info, H5P_DEFAULT) < 0) rfail(path_, "no object " + object);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    const ssize_t n = H5Aget_name_by_idx(static_cast<hid_t>(id_), object.c_str(), H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string s(static_cast<std::size_t>(n), '\0');
    H5Aget_name_by_idx(static_cast<hid_t>(id_), object.c_str(), H5_INDEX_NAME, H5_ITER_INC, i, s.data(), static_cast<std::size_t>(n) + 1,
                       H5P_DEFAULT);
    out.push_back(s);
  }
  return out;
}

bool H5File::has_attr(const std::string& object, const std::string& name) const {
  return exists(object) && H5Aexists_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string H5File::attr_string(const std::string& object, const std::string& name) const {
  if (!has_attr(object, name)) rfail(path_, "no attribute " + name + " on " + object);
  // The object is opened first: HDF5 1.10 reads a variable-length attribute reached by name
  // through an external link from the wrong file's heap.
  Id o{H5Oopen(static_cast<hid_t>(id_), object.c_str(), H5P_DEFAULT), H5Oclose};
  Id a{H5Aopen(o, name.c_str(), H5P_DEFAULT), H5Aclose};
  Id t{string_type(), H5Tclose};
  Id ft{H5Aget_type(a), H5Tclose};
  if (H5Tget_class(ft) != H5T_STRING) rfail(path_, object + "@" + name + " is not a string");
  char* p = nullptr;
  if (H5Aread(a, t, &p) < 0) rfail(path_, "cannot read attribute " + object + "@" + name);
  std::string s = p ? p : "";
  Id sp{H5Aget_space(a), H5Sclose};
  H5Dvlen_reclaim(t, sp, H5P_DEFAULT, &p);
  return s;
}

double H5File::attr_double(const std::string& object, const std::string& name) const {
  if (!has_attr(object, name)) rfail(path_, "no attribute " + name + " on " + object);
  Id o{H5Oopen(static_cast<hid_t>(id_), object.c_str(), H5P_DEFAULT), H5Oclose};
  Id a{H5Aopen(o, name.c_str(), H5P_DEFAULT), H5Aclose};
  double v = 0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) rfail(path_, "cannot read attribute " + object + "@" + name);
  return v;
}

}  // namespace pcavr::dataset
