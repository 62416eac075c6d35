#pragma once
// A thin RAII layer over the HDF5 C library for vekta's results files (readable by h5py).
#include <hdf5.h>

#include <string>
#include <vector>

namespace vekta::io {

class H5File {
 public:
  enum class Mode { create, read_write, read_only };
  H5File(const std::string& path, Mode mode);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  const std::string& path() const { return path_; }
  bool exists(const std::string& object) const;

  /// A variable-length UTF-8 string dataset (h5py reads it as bytes or str).
  void write_string(const std::string& dataset, const std::string& value);
  std::string read_string(const std::string& dataset) const;
  /// A double dataset of the given shape (row-major, C order, as h5py shows it).
  void write_doubles(const std::string& dataset, const double* data,
                     const std::vector<hsize_t>& shape);
  void write_scalar(const std::string& dataset, double value);
  std::vector<double> read_doubles(const std::string& dataset,
                                   std::vector<hsize_t>* shape = nullptr) const;
  /// Append one row of shape `row_shape` to an extendible dataset (created on first use,
  /// chunked, unlimited first dimension): the dataset has shape (rows, row_shape...).
  void append_row(const std::string& dataset, const double* row,
                  const std::vector<hsize_t>& row_shape = {});
  /// Number of rows of an extendible dataset (0 if absent).
  hsize_t rows(const std::string& dataset) const;
  /// Shrink an extendible dataset to its first `n` rows (used when resuming a run).
  void truncate_rows(const std::string& dataset, hsize_t n);
  /// Replace (or create) a fixed-shape double dataset.
  void replace_doubles(const std::string& dataset, const double* data,
                       const std::vector<hsize_t>& shape);
  void flush();

  /// A 32-bit integer dataset of the given shape (row-major), e.g. a connectivity table.
  void write_ints(const std::string& dataset, const int* data, const std::vector<hsize_t>& shape);
  /// A virtual dataset (HDF5 VDS) of `shape`: a view of the hyperslab [start, start + count) of
  /// `source` in this file, no data copied; the two selections hold as many elements.
  void write_view(const std::string& dataset, const std::vector<hsize_t>& shape,
                  const std::string& source, const std::vector<hsize_t>& start,
                  const std::vector<hsize_t>& count);
  /// A double dataset of `shape` that reads `value` everywhere: its fill value, with no storage
  /// allocated (it is never written).
  void write_constant(const std::string& dataset, const std::vector<hsize_t>& shape, double value);
  /// Unlink a dataset or group (and everything below it); nothing if absent.
  void remove(const std::string& object);

  /// String attribute on an object ("/" for the file).
  void set_attribute(const std::string& object, const std::string& name, const std::string& value);
  std::string attribute(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;

  hid_t id() const { return file_; }

 private:
  /// A dataset of `shape` (scalar if empty) of `file_type`, written from `memory_type` data.
  void write_array(const std::string& dataset, hid_t file_type, hid_t memory_type, const void* data,
                   const std::vector<hsize_t>& shape);

  std::string path_;
  hid_t file_ = -1;
};

/// Writes the root attributes `vekta_version` and `vekta_commit` (core/build_info.hpp): which
/// build wrote the file. Every run, case and curve file carries them.
void stamp_provenance(H5File& h5);

}  // namespace vekta::io
