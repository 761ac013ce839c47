/// @file FieldWriter.cpp
/// HDF5 1.10 C API snapshots and their XDMF 3 index.
#include "apps/io/FieldWriter.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "apps/io/AtomicFile.hpp"
#include "apps/io/Hdf5Handle.hpp"

namespace slamsph::app {
namespace {

using h5::checked;
using h5::checkStatus;
using h5::createFile;
using h5::Handle;
using h5::openFile;
using h5::ScopedErrorSilence;
using h5::untimedCreation;
using h5::writeStringAttribute;

/// "snap_000003" for "/snap_000003" or "snap_000003".
std::string stripSlash(const std::string& group) {
  return !group.empty() && group.front() == '/' ? group.substr(1) : group;
}

/// Absolute HDF5 path "/group/name" (`group` with or without its leading '/').
std::string datasetPath(const std::string& group, const std::string& name) {
  std::string full(1, '/');
  full += stripSlash(group);
  full += '/';
  full += name;
  return full;
}

/// Index NNNNNN of a name "snap_NNNNNN", or -1 when the name is not a snapshot's.
long long snapshotIndex(const std::string& name) {
  const std::string prefix = "snap_";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  long long index = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || index > 1'000'000'000'000LL) return -1;
    index = 10 * index + (name[i] - '0');
  }
  return index;
}

std::vector<std::string> listSnapshotsOf(hid_t file, const std::string& path) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    if (snapshotIndex(name) >= 0) static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  };
  hsize_t position = 0;
  checkStatus(H5Literate(file, H5_INDEX_NAME, H5_ITER_INC, &position, collect, &names),
              "cannot list " + path);
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return snapshotIndex(a) < snapshotIndex(b);
  });
  return names;
}

double readTime(hid_t file, const std::string& path, const std::string& group) {
  const std::string what = "cannot read " + path + ":/" + group + " time_s";
  Handle attr = checked(H5Aopen_by_name(file, group.c_str(), "time_s", H5P_DEFAULT, H5P_DEFAULT),
                        H5Aclose, what);
  double time_s = 0.0;
  checkStatus(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &time_s), what);
  return time_s;
}

/// Reads a one-dimensional dataset `group/name` converted to the memory type `mem_type`.
template <typename T>
std::vector<T> readDataset(const std::string& path, const std::string& group,
                           const std::string& name, hid_t mem_type) {
  ScopedErrorSilence silence;
  const std::string full = datasetPath(group, name);
  const std::string what = "cannot read " + path + ":" + full;
  Handle file = openFile(path, false);
  Handle dset = checked(H5Dopen2(file.get(), full.c_str(), H5P_DEFAULT), H5Dclose, what);
  Handle space = checked(H5Dget_space(dset.get()), H5Sclose, what);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) {
    throw std::runtime_error(what + ": not one-dimensional");
  }
  hsize_t n = 0;
  checkStatus(H5Sget_simple_extent_dims(space.get(), &n, nullptr), what);
  std::vector<T> values(n);
  if (n > 0) {
    checkStatus(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), what);
  }
  return values;
}

/// Number of entries of the one-dimensional dataset `group/name`.
std::size_t readCount(hid_t file, const std::string& path, const std::string& group,
                      const char* name = "x") {
  const std::string full = datasetPath(group, name);
  const std::string what = "cannot read " + path + ":" + full;
  Handle dset = checked(H5Dopen2(file, full.c_str(), H5P_DEFAULT), H5Dclose, what);
  Handle space = checked(H5Dget_space(dset.get()), H5Sclose, what);
  hsize_t n = 0;
  if (H5Sget_simple_extent_ndims(space.get()) != 1) {
    throw std::runtime_error(what + ": not one-dimensional");
  }
  checkStatus(H5Sget_simple_extent_dims(space.get(), &n, nullptr), what);
  return static_cast<std::size_t>(n);
}

/// One dataset of a snapshot: its name, file and memory types, data and units.
struct DatasetSpec {
  const char* name;
  hid_t file_type;
  hid_t mem_type;
  const void* data;
  const char* units;
};

void writeSnapshotDataset(hid_t group, std::size_t n, const DatasetSpec& spec,
                          const std::string& what) {
  const hsize_t dims = n;
  Handle dset = h5::writeDataset(group, spec.name, 1, &dims, spec.file_type, spec.mem_type,
                                 spec.data, n == 0, what);
  writeStringAttribute(dset.get(), "units", spec.units, what + "/" + spec.name);
}

/// `%.17g` text of `value` (round-trips a double).
std::string exactText(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

/// One XDMF DataItem pointing at `fields.h5:/group/name`.
void appendDataItem(std::string& out, std::size_t n, const std::string& group, const char* name,
                    const char* number_type) {
  out += "          <DataItem Dimensions=\"" + std::to_string(n) + "\" NumberType=\"" +
         number_type + "\" Precision=\"8\" Format=\"HDF\">fields.h5:/" + group + "/" + name +
         "</DataItem>\n";
}

/// The datasets every snapshot has, in the order they are written.
constexpr const char* kDatasetNames[] = {"x", "y", "vx", "vy", "rho", "p", "h", "mass", "id"};

/// What makes group `group` of the open file `file` (at `path`) an incomplete snapshot, as a
/// writer cut short (killed, disk full) leaves it: "" when it has its time_s attribute and all
/// nine datasets, of one length; else what is missing ("no dataset 'rho'").
std::string snapshotDefect(hid_t file, const std::string& path, const std::string& group) {
  if (H5Aexists_by_name(file, group.c_str(), "time_s", H5P_DEFAULT) <= 0) {
    return "no attribute time_s";
  }
  std::size_t n = 0;
  for (const char* name : kDatasetNames) {
    if (H5Lexists(file, datasetPath(group, name).c_str(), H5P_DEFAULT) <= 0) {
      return std::string("no dataset '") + name + "'";
    }
    std::size_t count = 0;
    try {
      count = readCount(file, path, group, name);
    } catch (const std::exception&) {
      return std::string("dataset '") + name + "' unreadable";
    }
    if (name != kDatasetNames[0] && count != n) return "datasets of different lengths";
    n = count;
  }
  return "";
}

}  // namespace

FieldWriter::FieldWriter(const std::string& directory, Mode mode)
    : h5_path_(directory + "/fields.h5"), xdmf_path_(directory + "/fields.xdmf") {
  ScopedErrorSilence silence;
  if (mode == Mode::Append && std::filesystem::exists(h5_path_)) {
    try {
      readEntries();
    } catch (const std::exception& error) {
      // Cut short beyond repair (its metadata broken): kept aside, and a new file started.
      const std::string aside = h5_path_ + ".broken";
      std::filesystem::rename(h5_path_, aside);
      createFile(h5_path_);
      entries_.clear();
      recovery_note_ = h5_path_ + " could not be read (" + error.what() + "): moved to " + aside +
                       "; the snapshots start anew";
    }
  } else {
    createFile(h5_path_);  // the returned handle closes the new, empty file at once
  }
  writeXdmf();
}

void FieldWriter::readEntries() {
  entries_.clear();
  const std::vector<std::string> broken = readCompleteEntries();
  if (broken.empty()) return;
  // A writer cut short (killed, disk full) leaves its last snapshot incomplete: unlinked, so
  // that the numbering goes on after the last complete one.
  Handle writable = openFile(h5_path_, true);
  for (const std::string& name : broken) {
    checkStatus(H5Ldelete(writable.get(), name.c_str(), H5P_DEFAULT),
                "cannot unlink " + h5_path_ + ":/" + name);
  }
  checkStatus(H5Fflush(writable.get(), H5F_SCOPE_GLOBAL), "cannot flush " + h5_path_);
}

std::vector<std::string> FieldWriter::readCompleteEntries() {
  Handle file = openFile(h5_path_, false);
  std::vector<std::string> broken;
  std::string defects;
  for (const std::string& name : listSnapshotsOf(file.get(), h5_path_)) {
    const std::string defect = snapshotDefect(file.get(), h5_path_, name);
    if (!defect.empty()) {
      broken.push_back(name);
      if (!defects.empty()) defects += ", ";
      defects += name;
      defects += " (";
      defects += defect;
      defects += ")";
      continue;
    }
    Entry entry;
    entry.group = name;
    entry.time_s = readTime(file.get(), h5_path_, name);
    entry.n = readCount(file.get(), h5_path_, name);
    entry.index = static_cast<std::size_t>(snapshotIndex(name));
    entries_.push_back(entry);
  }
  if (broken.empty()) return broken;
  recovery_note_ = h5_path_ + ": incomplete snapshot(s) removed: " + defects + "; the last " +
                   "complete one is " +
                   (entries_.empty() ? std::string("none")
                                     : entries_.back().group +
                                           " at t = " + exactText(entries_.back().time_s) + " s");
  return broken;
}

void FieldWriter::write(double time_s, const FieldView& v) {
  const DatasetSpec specs[] = {
      {"x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.x, "m"},
      {"y", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.y, "m"},
      {"vx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.vx, "m/s"},
      {"vy", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.vy, "m/s"},
      {"rho", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.rho, "kg/m^3"},
      {"p", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.p, "Pa"},
      {"h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.h, "m"},
      {"mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.m, "kg/m"},
      {"id", H5T_STD_I64LE, H5T_NATIVE_INT64, v.id, "1"},
  };
  if (v.n > 0) {
    for (const DatasetSpec& spec : specs) {
      if (spec.data == nullptr) {
        throw std::invalid_argument(std::string("FieldWriter::write: FieldView.") + spec.name +
                                    " is null");
      }
    }
  }
  Entry entry;
  entry.index = entries_.empty() ? 0 : entries_.back().index + 1;
  char name[32];
  std::snprintf(name, sizeof name, "snap_%06zu", entry.index);
  entry.group = name;
  entry.time_s = time_s;
  entry.n = v.n;

  {
    ScopedErrorSilence silence;
    const std::string what = "cannot write " + h5_path_ + ":/" + entry.group;
    Handle file = openFile(h5_path_, true);
    Handle group = checked(H5Gcreate2(file.get(), entry.group.c_str(), H5P_DEFAULT,
                                      untimedCreation(H5P_GROUP_CREATE, what).get(), H5P_DEFAULT),
                           H5Gclose, what);
    {
      Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, what);
      Handle attr = checked(
          H5Acreate2(group.get(), "time_s", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose, what + " time_s");
      checkStatus(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &time_s), what + " time_s");
    }
    for (const DatasetSpec& spec : specs)
      writeSnapshotDataset(group.get(), v.n, spec, what);
    checkStatus(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "cannot flush " + h5_path_);
  }
  entries_.push_back(entry);
  writeXdmf();
}

void FieldWriter::dropSnapshotsAfter(double time_s) {
  const auto later = [time_s](const Entry& e) { return e.time_s > time_s; };
  if (std::none_of(entries_.begin(), entries_.end(), later)) return;
  {
    ScopedErrorSilence silence;
    Handle file = openFile(h5_path_, true);
    for (const Entry& e : entries_) {
      if (later(e)) {
        checkStatus(H5Ldelete(file.get(), e.group.c_str(), H5P_DEFAULT),
                    "cannot unlink " + h5_path_ + ":/" + e.group);
      }
    }
    checkStatus(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "cannot flush " + h5_path_);
  }
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(), later), entries_.end());
  writeXdmf();
}

void FieldWriter::writeXdmf() const {
  std::string out;
  out += "<?xml version=\"1.0\" ?>\n";
  out += "<Xdmf Version=\"3.0\">\n";
  out += "  <Domain>\n";
  out += "    <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const char* scalars[] = {"vx", "vy", "rho", "p", "h", "mass"};
  for (const Entry& e : entries_) {
    out += "      <Grid Name=\"" + e.group + "\" GridType=\"Uniform\">\n";
    out += "        <Time Value=\"" + exactText(e.time_s) + "\"/>\n";
    out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" +
           std::to_string(e.n) + "\" NodesPerElement=\"1\"/>\n";
    out += "        <Geometry GeometryType=\"X_Y\">\n";
    appendDataItem(out, e.n, e.group, "x", "Float");
    appendDataItem(out, e.n, e.group, "y", "Float");
    out += "        </Geometry>\n";
    for (const char* name : scalars) {
      out += std::string("        <Attribute Name=\"") + name +
             "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      appendDataItem(out, e.n, e.group, name, "Float");
      out += "        </Attribute>\n";
    }
    out += "        <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    appendDataItem(out, e.n, e.group, "id", "Int");
    out += "        </Attribute>\n";
    out += "      </Grid>\n";
  }
  out += "    </Grid>\n";
  out += "  </Domain>\n";
  out += "</Xdmf>\n";
  writeFileAtomically(xdmf_path_, out);
}

std::vector<std::string> listSnapshots(const std::string& h5_path) {
  ScopedErrorSilence silence;
  Handle file = openFile(h5_path, false);
  return listSnapshotsOf(file.get(), h5_path);
}

double snapshotTime(const std::string& h5_path, const std::string& group) {
  ScopedErrorSilence silence;
  Handle file = openFile(h5_path, false);
  return readTime(file.get(), h5_path, stripSlash(group));
}

std::vector<double> readDoubleDataset(const std::string& h5_path, const std::string& group,
                                      const std::string& name) {
  return readDataset<double>(h5_path, group, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> readIntDataset(const std::string& h5_path, const std::string& group,
                                         const std::string& name) {
  return readDataset<std::int64_t>(h5_path, group, name, H5T_NATIVE_INT64);
}

}  // namespace slamsph::app
