/// @file Hdf5Handle.cpp
/// HDF5 1.10 C API helpers.
#include "apps/io/Hdf5Handle.hpp"

#include <algorithm>
#include <stdexcept>

namespace slamsph::app::h5 {

ScopedErrorSilence::ScopedErrorSilence() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ScopedErrorSilence::~ScopedErrorSilence() {
  H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

std::string lastError() {
  std::string text;
  auto walk = [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
    if (n == 0 && err != nullptr && err->desc != nullptr) {
      *static_cast<std::string*>(out) =
          std::string(err->func_name != nullptr ? err->func_name : "") + ": " + err->desc;
    }
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, walk, &text);
  return text;
}

Handle checked(hid_t id, Handle::Closer closer, const std::string& what) {
  if (id < 0) throw std::runtime_error(what + ": " + lastError());
  return Handle(id, closer);
}

void checkStatus(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(what + ": " + lastError());
}

namespace {
/// File access properties: no file locking (HDF5 >= 1.10.7; older versions honour
/// HDF5_USE_FILE_LOCKING=FALSE).
Handle fileAccess() {
  Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
#if H5_VERSION_GE(1, 10, 7)
  checkStatus(H5Pset_file_locking(fapl.get(), 0, 1), "H5Pset_file_locking");
#endif
  return fapl;
}

/// The dataset `name` under `parent`, its element count checked against `what`.
std::pair<Handle, hsize_t> openDataset(hid_t parent, const char* name, const std::string& what) {
  Handle dset = checked(H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose, what);
  Handle space = checked(H5Dget_space(dset.get()), H5Sclose, what);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw std::runtime_error(what + ": " + lastError());
  return {std::move(dset), static_cast<hsize_t>(n)};
}
}  // namespace

Handle createFile(const std::string& path) {
  Handle fapl = fileAccess();
  return checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose,
                 "cannot create " + path);
}

Handle openFile(const std::string& path, bool writable) {
  Handle fapl = fileAccess();
  return checked(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get()),
                 H5Fclose, "cannot open " + path);
}

void writeStringAttribute(hid_t object, const char* name, const std::string& value,
                          const std::string& what) {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, what);
  checkStatus(H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1)), what);
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, what);
  Handle attr = checked(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        H5Aclose, what);
  checkStatus(H5Awrite(attr.get(), type.get(), value.c_str()), what);
}

std::string readStringAttribute(hid_t object, const char* name, const std::string& what) {
  Handle attr = checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, what + " " + name);
  Handle type = checked(H5Aget_type(attr.get()), H5Tclose, what + " " + name);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) {
    throw std::runtime_error(what + " " + name + ": not a fixed-length string");
  }
  std::string value(H5Tget_size(type.get()), '\0');
  checkStatus(H5Aread(attr.get(), type.get(), value.data()), what + " " + name);
  value.resize(std::min(value.size(), value.find('\0')));
  return value;
}

void writeDoubleAttribute(hid_t object, const char* name, double value, const std::string& what) {
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, what);
  Handle attr =
      checked(H5Acreate2(object, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, what + " " + name);
  checkStatus(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), what + " " + name);
}

double readDoubleAttribute(hid_t object, const char* name, const std::string& what) {
  Handle attr = checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, what + " " + name);
  double value = 0.0;
  checkStatus(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value), what + " " + name);
  return value;
}

Handle untimedCreation(hid_t cls, const std::string& what) {
  Handle plist = checked(H5Pcreate(cls), H5Pclose, what);
  checkStatus(H5Pset_obj_track_times(plist.get(), false), what);
  return plist;
}

Handle writeDataset(hid_t parent, const char* name, int rank, const hsize_t* dims, hid_t file_type,
                    hid_t mem_type, const void* data, bool empty, const std::string& what) {
  Handle space = checked(H5Screate_simple(rank, dims, nullptr), H5Sclose, what);
  Handle dcpl = untimedCreation(H5P_DATASET_CREATE, what);
  Handle dset = checked(
      H5Dcreate2(parent, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
      H5Dclose, what + "/" + name);
  if (!empty) {
    checkStatus(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                what + "/" + name);
  }
  return dset;
}

void writeDoubles(hid_t parent, const char* name, std::span<const double> data, std::size_t cols,
                  const std::string& what) {
  cols = std::max<std::size_t>(cols, 1);
  const hsize_t dims[2] = {data.size() / cols, cols};
  writeDataset(parent, name, cols == 1 ? 1 : 2, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
               data.data(), data.empty(), what);
}

void writeInt64s(hid_t parent, const char* name, std::span<const std::int64_t> data,
                 const std::string& what) {
  const hsize_t dims = data.size();
  writeDataset(parent, name, 1, &dims, H5T_STD_I64LE, H5T_NATIVE_INT64, data.data(), data.empty(),
               what);
}

std::vector<double> readDoubles(hid_t parent, const char* name, const std::string& what) {
  auto [dset, n] = openDataset(parent, name, what + "/" + name);
  std::vector<double> values(n);
  if (n > 0) {
    checkStatus(
        H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        what + "/" + name);
  }
  return values;
}

std::vector<std::int64_t> readInt64s(hid_t parent, const char* name, const std::string& what) {
  auto [dset, n] = openDataset(parent, name, what + "/" + name);
  std::vector<std::int64_t> values(n);
  if (n > 0) {
    checkStatus(H5Dread(dset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                what + "/" + name);
  }
  return values;
}

}  // namespace slamsph::app::h5
