#include "io/h5file.hpp"

#include "core/build_info.hpp"

#include <algorithm>
#include <stdexcept>

namespace vekta::io {
namespace {

[[noreturn]] void h5_fail(const std::string& what, const std::string& path) {
  throw std::runtime_error("HDF5: " + what + " (" + path + ")");
}

/// Property list that creates missing parent groups.
hid_t intermediate_groups() {
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  return lcpl;
}

hid_t string_type() {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

}  // namespace

H5File::H5File(const std::string& path, Mode mode) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported through exceptions
  switch (mode) {
    case Mode::create:
      file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      break;
    case Mode::read_write:
      file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      break;
    case Mode::read_only:
      file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      break;
  }
  if (file_ < 0) h5_fail("cannot open file", path);
}

H5File::~H5File() {
  if (file_ >= 0) H5Fclose(file_);
}

bool H5File::exists(const std::string& object) const {
  // Check each prefix: H5Lexists fails on a missing intermediate group.
  size_t pos = 0;
  while ((pos = object.find('/', pos + 1)) != std::string::npos)
    if (H5Lexists(file_, object.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file_, object.c_str(), H5P_DEFAULT) > 0;
}

void H5File::write_string(const std::string& dataset, const std::string& value) {
  const hid_t type = string_type();
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t lcpl = intermediate_groups();
  const hid_t ds = H5Dcreate2(file_, dataset.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  const char* ptr = value.c_str();
  const herr_t st = ds < 0 ? -1 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &ptr);
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(lcpl);
  H5Sclose(space);
  H5Tclose(type);
  if (st < 0) h5_fail("cannot write string " + dataset, path_);
}

std::string H5File::read_string(const std::string& dataset) const {
  const hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) h5_fail("no dataset " + dataset, path_);
  const hid_t file_type = H5Dget_type(ds);
  std::string out;
  herr_t st;
  if (H5Tis_variable_str(file_type) > 0) {
    const hid_t type = string_type();
    H5Tset_cset(type, H5Tget_cset(file_type));  // h5py writes bytes as ASCII, vekta as UTF-8
    char* ptr = nullptr;
    st = H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &ptr);
    if (st >= 0 && ptr) out = ptr;
    if (ptr) H5free_memory(ptr);
    H5Tclose(type);
  } else {  // a fixed-length string, as h5py writes for bytes
    const size_t n = H5Tget_size(file_type);
    std::vector<char> buf(n + 1, '\0');
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, n);
    H5Tset_cset(type, H5Tget_cset(file_type));
    st = H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    out = std::string(buf.data());
    H5Tclose(type);
  }
  H5Tclose(file_type);
  H5Dclose(ds);
  if (st < 0) h5_fail("cannot read string " + dataset, path_);
  return out;
}

void H5File::write_array(const std::string& dataset, hid_t file_type, hid_t memory_type,
                         const void* data, const std::vector<hsize_t>& shape) {
  const hid_t space = shape.empty()
                          ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  const hid_t lcpl = intermediate_groups();
  const hid_t ds =
      H5Dcreate2(file_, dataset.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = ds < 0 ? -1 : H5Dwrite(ds, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(lcpl);
  H5Sclose(space);
  if (st < 0) h5_fail("cannot write " + dataset, path_);
}

void H5File::write_doubles(const std::string& dataset, const double* data,
                           const std::vector<hsize_t>& shape) {
  write_array(dataset, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, shape);
}

void H5File::write_scalar(const std::string& dataset, double value) {
  write_doubles(dataset, &value, {});
}

std::vector<double> H5File::read_doubles(const std::string& dataset,
                                         std::vector<hsize_t>* shape) const {
  const hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) h5_fail("no dataset " + dataset, path_);
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  std::vector<double> out(count);
  const herr_t st = H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(ds);
  if (st < 0) h5_fail("cannot read " + dataset, path_);
  if (shape) *shape = dims;
  return out;
}

void H5File::append_row(const std::string& dataset, const double* row,
                        const std::vector<hsize_t>& row_shape) {
  std::vector<hsize_t> dims{0};
  dims.insert(dims.end(), row_shape.begin(), row_shape.end());
  const int rank = static_cast<int>(dims.size());
  hid_t ds;
  if (!exists(dataset)) {
    std::vector<hsize_t> maxdims = dims, chunk = dims;
    maxdims[0] = H5S_UNLIMITED;
    hsize_t row_size = 1;
    for (hsize_t d : row_shape) row_size *= d;
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(256, 65536 / std::max<hsize_t>(1, row_size)));
    const hid_t space = H5Screate_simple(rank, dims.data(), maxdims.data());
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, rank, chunk.data());
    const hid_t lcpl = intermediate_groups();
    ds = H5Dcreate2(file_, dataset.c_str(), H5T_IEEE_F64LE, space, lcpl, dcpl, H5P_DEFAULT);
    H5Pclose(lcpl);
    H5Pclose(dcpl);
    H5Sclose(space);
  } else {
    ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  }
  if (ds < 0) h5_fail("cannot open extendible dataset " + dataset, path_);
  hid_t space = H5Dget_space(ds);
  std::vector<hsize_t> cur(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space, cur.data(), nullptr);
  H5Sclose(space);
  std::vector<hsize_t> grown = cur, start(static_cast<size_t>(rank), 0), count = cur;
  grown[0] = cur[0] + 1;
  start[0] = cur[0];
  count[0] = 1;
  herr_t st = H5Dset_extent(ds, grown.data());
  space = H5Dget_space(ds);
  st = st < 0 ? st
              : H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(),
                                    nullptr);
  const hid_t mem = H5Screate_simple(rank, count.data(), nullptr);
  st = st < 0 ? st : H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, row);
  H5Sclose(mem);
  H5Sclose(space);
  H5Dclose(ds);
  if (st < 0) h5_fail("cannot append to " + dataset, path_);
}

hsize_t H5File::rows(const std::string& dataset) const {
  if (!exists(dataset)) return 0;
  const hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 1)), 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(ds);
  return rank > 0 ? dims[0] : 1;
}

void H5File::truncate_rows(const std::string& dataset, hsize_t n) {
  const hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) h5_fail("no dataset " + dataset, path_);
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  dims[0] = std::min(dims[0], n);
  const herr_t st = H5Dset_extent(ds, dims.data());
  H5Dclose(ds);
  if (st < 0) h5_fail("cannot truncate " + dataset, path_);
}

void H5File::replace_doubles(const std::string& dataset, const double* data,
                             const std::vector<hsize_t>& shape) {
  if (exists(dataset)) {
    const hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(ds);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    if (dims == shape) {  // same shape: overwrite in place, no file growth
      const herr_t st = H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
      H5Dclose(ds);
      if (st < 0) h5_fail("cannot write " + dataset, path_);
      return;
    }
    H5Dclose(ds);
    H5Ldelete(file_, dataset.c_str(), H5P_DEFAULT);
  }
  write_doubles(dataset, data, shape);
}

void H5File::flush() {
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void H5File::write_ints(const std::string& dataset, const int* data,
                        const std::vector<hsize_t>& shape) {
  write_array(dataset, H5T_STD_I32LE, H5T_NATIVE_INT, data, shape);
}

void H5File::write_view(const std::string& dataset, const std::vector<hsize_t>& shape,
                        const std::string& source, const std::vector<hsize_t>& start,
                        const std::vector<hsize_t>& count) {
  const hid_t src = H5Dopen2(file_, source.c_str(), H5P_DEFAULT);
  if (src < 0) h5_fail("no dataset " + source, path_);
  const hid_t src_space = H5Dget_space(src);
  H5Dclose(src);
  const hid_t space = H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  herr_t st =
      H5Sselect_hyperslab(src_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  st = st < 0 ? st : H5Sselect_all(space);
  st = st < 0 ? st : H5Pset_virtual(dcpl, space, ".", source.c_str(), src_space);  // ".": this file
  const hid_t lcpl = intermediate_groups();
  const hid_t ds =
      st < 0 ? -1
             : H5Dcreate2(file_, dataset.c_str(), H5T_IEEE_F64LE, space, lcpl, dcpl, H5P_DEFAULT);
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(lcpl);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Sclose(src_space);
  if (ds < 0) h5_fail("cannot create the view " + dataset + " of " + source, path_);
}

void H5File::write_constant(const std::string& dataset, const std::vector<hsize_t>& shape,
                            double value) {
  const hid_t space = H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_fill_value(dcpl, H5T_NATIVE_DOUBLE, &value);
  H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);  // never written, so never allocated
  const hid_t lcpl = intermediate_groups();
  const hid_t ds =
      H5Dcreate2(file_, dataset.c_str(), H5T_IEEE_F64LE, space, lcpl, dcpl, H5P_DEFAULT);
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(lcpl);
  H5Pclose(dcpl);
  H5Sclose(space);
  if (ds < 0) h5_fail("cannot create " + dataset, path_);
}

void H5File::remove(const std::string& object) {
  if (exists(object) && H5Ldelete(file_, object.c_str(), H5P_DEFAULT) < 0)
    h5_fail("cannot remove " + object, path_);
}

void H5File::set_attribute(const std::string& object, const std::string& name,
                           const std::string& value) {
  if (H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT);
  const hid_t type = string_type();
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate_by_name(file_, object.c_str(), name.c_str(), type, space,
                                       H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const char* ptr = value.c_str();
  const herr_t st = attr < 0 ? -1 : H5Awrite(attr, type, &ptr);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  if (st < 0) h5_fail("cannot write attribute " + name + " on " + object, path_);
}

bool H5File::has_attribute(const std::string& object, const std::string& name) const {
  return H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string H5File::attribute(const std::string& object, const std::string& name) const {
  const hid_t attr = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) h5_fail("no attribute " + name + " on " + object, path_);
  const hid_t type = string_type();
  char* ptr = nullptr;
  const herr_t st = H5Aread(attr, type, &ptr);
  std::string out = (st >= 0 && ptr) ? std::string(ptr) : std::string();
  if (ptr) H5free_memory(ptr);
  H5Tclose(type);
  H5Aclose(attr);
  if (st < 0) h5_fail("cannot read attribute " + name, path_);
  return out;
}

void stamp_provenance(H5File& h5) {
  h5.set_attribute("/", "vekta_version", build_info::version());
  h5.set_attribute("/", "vekta_commit", build_info::commit());
}

}  // namespace vekta::io
