#pragma once
/// @file FieldWriter.hpp
/// Fluid-particle snapshots: HDF5 heavy data (`fields.h5`) plus an XDMF index (`fields.xdmf`)
/// that ParaView opens as a time series of point clouds.
///
/// Layout of `fields.h5`: one group per snapshot, `/snap_NNNNNN` (NNNNNN = 0-based index, six
/// digits), with attribute `time_s` (float64) and float64 datasets x, y [m], vx, vy [m/s],
/// rho [kg/m^3], p [Pa], h [m], mass [kg/m] plus int64 dataset id, each of one dimension with
/// one entry per fluid particle and a string attribute `units`.
///
/// The file is opened, written and closed for every snapshot, so between snapshots it is complete
/// on disk, holds no lock, and a viewer may read it while the run goes on. The writer disables
/// HDF5 file locking so that a reader holding the file open never makes a snapshot fail.
/// Serial HDF5 is not thread-safe: call everything here from one thread.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace slamsph::app {

/// Read-only view of the fluid-particle arrays of one snapshot: every pointer refers to `n`
/// values (SI units; mass per unit length in 2-D); none may be null when n > 0.
struct FieldView {
  std::size_t n = 0;                 ///< number of fluid particles
  const double* x = nullptr;         ///< position x [m]
  const double* y = nullptr;         ///< position y [m]
  const double* vx = nullptr;        ///< velocity x [m/s]
  const double* vy = nullptr;        ///< velocity y [m/s]
  const double* rho = nullptr;       ///< density [kg/m^3]
  const double* p = nullptr;         ///< pressure [Pa]
  const double* h = nullptr;         ///< smoothing length [m]
  const double* m = nullptr;         ///< mass per unit length [kg/m]
  const std::int64_t* id = nullptr;  ///< permanent particle identifier
};

/// Appends fluid snapshots to `directory/fields.h5` and keeps `directory/fields.xdmf` in step.
class FieldWriter {
 public:
  /// What to do with an existing `fields.h5`.
  enum class Mode {
    Truncate,  ///< start a new file (an existing one is replaced)
    Append     ///< keep the snapshots of an existing file and continue their numbering (resume)
  };

  /// Opens the output of `directory` (which must exist). Truncate creates an empty fields.h5;
  /// Append reads the snapshots already in fields.h5 (creating it when absent). A snapshot that
  /// a writer cut short left incomplete (no time_s, a dataset missing, or datasets of different
  /// lengths) is removed, and a file that cannot
  /// be read at all is moved to fields.h5.broken and started anew; recoveryNote() says which.
  /// Either way fields.xdmf is rewritten to match. Throws std::runtime_error naming the path on
  /// failure.
  explicit FieldWriter(const std::string& directory, Mode mode = Mode::Truncate);

  /// Writes group `/snap_NNNNNN` with the arrays of `v` and attribute time_s = `time_s` [s],
  /// flushes and closes fields.h5, then atomically rewrites fields.xdmf.
  void write(double time_s, const FieldView& v);

  /// Unlinks every snapshot whose time is later than `time_s` [s] (a resumed run that restarts
  /// from an earlier checkpoint calls this before writing again); numbering continues after the
  /// last snapshot kept. HDF5 does not reclaim the space of unlinked data.
  void dropSnapshotsAfter(double time_s);

  /// What Append found broken and did about it ("" when nothing).
  const std::string& recoveryNote() const { return recovery_note_; }
  /// Number of snapshots in the file.
  std::size_t snapshotCount() const { return entries_.size(); }
  /// Path of fields.h5.
  const std::string& h5Path() const { return h5_path_; }
  /// Path of fields.xdmf.
  const std::string& xdmfPath() const { return xdmf_path_; }

 private:
  /// What the XDMF index needs to know of one snapshot.
  struct Entry {
    std::string group;      ///< group name without the leading '/'
    double time_s = 0.0;    ///< simulated time [s]
    std::size_t n = 0;      ///< number of particles
    std::size_t index = 0;  ///< NNNNNN of the group name
  };

  void readEntries();
  /// Reads the complete snapshots into entries_; returns the names of the incomplete ones.
  std::vector<std::string> readCompleteEntries();
  void writeXdmf() const;

  std::string h5_path_;
  std::string xdmf_path_;
  std::vector<Entry> entries_;
  std::string recovery_note_;
};

/// Names of the snapshot groups of `h5_path` (without '/'), in snapshot order.
/// Throws std::runtime_error naming the path when the file cannot be read.
std::vector<std::string> listSnapshots(const std::string& h5_path);

/// Attribute time_s [s] of snapshot `group` ("snap_000003" or "/snap_000003") of `h5_path`.
double snapshotTime(const std::string& h5_path, const std::string& group);

/// Dataset `name` of snapshot `group` of `h5_path`, converted to float64.
std::vector<double> readDoubleDataset(const std::string& h5_path, const std::string& group,
                                      const std::string& name);

/// Dataset `name` of snapshot `group` of `h5_path`, converted to int64.
std::vector<std::int64_t> readIntDataset(const std::string& h5_path, const std::string& group,
                                         const std::string& name);

}  // namespace slamsph::app
