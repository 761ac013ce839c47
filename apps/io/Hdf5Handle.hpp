#pragma once
/// @file Hdf5Handle.hpp
/// Small RAII layer over the HDF5 1.10 C API shared by the field writer and the checkpoints:
/// owned identifiers, errors as exceptions, files without locking, typed arrays and attributes.

#include <hdf5.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace slamsph::app::h5 {

/// Turns HDF5's automatic error printing off for its lifetime and restores it afterwards:
/// failures are reported by the exceptions thrown here instead.
class ScopedErrorSilence {
 public:
  /// Saves and disables the automatic error printer.
  ScopedErrorSilence();
  /// Restores the saved printer.
  ~ScopedErrorSilence();
  ScopedErrorSilence(const ScopedErrorSilence&) = delete;
  ScopedErrorSilence& operator=(const ScopedErrorSilence&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  /// The close function of the identifier's kind.
  using Closer = herr_t (*)(hid_t);
  /// Takes ownership of `id`.
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  /// Takes over the identifier of `other`.
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  /// Closes the identifier.
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  /// The identifier.
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  Closer closer_;
};

/// Innermost description on HDF5's error stack ("" when empty).
std::string lastError();
/// Wraps `id` or throws std::runtime_error("what: hdf5 message") when it is negative.
Handle checked(hid_t id, Handle::Closer closer, const std::string& what);
/// Throws std::runtime_error("what: hdf5 message") when `status` is negative.
void checkStatus(herr_t status, const std::string& what);
/// Creates (truncates) `path`, without file locking.
Handle createFile(const std::string& path);
/// Opens `path` read-only or read-write, without file locking (so that a viewer holding the
/// file never makes a run fail).
Handle openFile(const std::string& path, bool writable);

/// Writes a scalar string attribute `name` on `object`.
void writeStringAttribute(hid_t object, const char* name, const std::string& value,
                          const std::string& what);
/// Reads the string attribute `name` of `object`.
std::string readStringAttribute(hid_t object, const char* name, const std::string& what);
/// Writes a scalar float64 attribute `name` on `object`.
void writeDoubleAttribute(hid_t object, const char* name, double value, const std::string& what);
/// Reads the scalar attribute `name` of `object` as float64.
double readDoubleAttribute(hid_t object, const char* name, const std::string& what);

/// Writes the float64 dataset `name` under `parent` with dimensions rows × cols (cols = 1: one
/// An object-creation property list of class `cls` (H5P_DATASET_CREATE, H5P_GROUP_CREATE)
/// without modification times: the same data then gives a byte-identical file.
Handle untimedCreation(hid_t cls, const std::string& what);

/// Writes the dataset `name` of `rank` dimensions `dims` (file type `file_type`) from `data`
/// (memory type `mem_type`; nothing is written when `empty`) into `parent`, without creation
/// times; returns the open dataset (for its attributes).
Handle writeDataset(hid_t parent, const char* name, int rank, const hsize_t* dims, hid_t file_type,
                    hid_t mem_type, const void* data, bool empty, const std::string& what);

/// dimension); `data` holds rows·cols values in row-major order.
void writeDoubles(hid_t parent, const char* name, std::span<const double> data, std::size_t cols,
                  const std::string& what);
/// Writes the one-dimensional int64 dataset `name` under `parent`.
void writeInt64s(hid_t parent, const char* name, std::span<const std::int64_t> data,
                 const std::string& what);
/// Reads dataset `name` under `parent` as float64, all its values in row-major order.
std::vector<double> readDoubles(hid_t parent, const char* name, const std::string& what);
/// Reads dataset `name` under `parent` as int64.
std::vector<std::int64_t> readInt64s(hid_t parent, const char* name, const std::string& what);

}  // namespace slamsph::app::h5
