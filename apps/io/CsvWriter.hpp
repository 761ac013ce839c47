#pragma once
/// @file CsvWriter.hpp
/// Numeric CSV time series (forces, probes, energies), flushed after every row so that the
/// file of a run that crashed is readable up to its last complete row.

#include <cstdio>
#include <string>
#include <vector>

namespace slamsph::app {

/// Writes a header line of column names, then one line of `%.17g` numbers per row
/// (non-finite values as nan, inf, -inf).
class CsvWriter {
 public:
  /// What to do with an existing file.
  enum class Mode {
    Truncate,  ///< start a new file with the header
    Append     ///< keep the rows of an existing file (resume)
  };

  /// Opens `path` with columns `header` (names must not be empty nor contain a comma, quote or
  /// line break). Truncate writes the header at once. Append keeps an existing file, whose
  /// header must equal `header`, dropping an incomplete last line; when the file is absent or
  /// empty it writes the header. Throws std::runtime_error naming the path on failure,
  /// std::invalid_argument for a bad header.
  CsvWriter(const std::string& path, const std::vector<std::string>& header,
            Mode mode = Mode::Truncate);

  /// Appends to the existing file `path`, taking the columns from its header line (must be
  /// Mode::Append); drops an incomplete last line. Throws std::runtime_error naming the path
  /// when the file is absent or has no header.
  CsvWriter(const std::string& path, Mode mode);

  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  /// Takes over the open file of `other`.
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&&) = delete;
  /// Closes the file.
  ~CsvWriter();

  /// Writes one row and flushes it to the operating system. Throws std::invalid_argument when
  /// values.size() differs from the number of columns, std::runtime_error on a write error.
  void row(const std::vector<double>& values);

  /// Drops every row whose first column (the time) is later than `t` (rows are in time order):
  /// a resumed run calls it before writing again. Throws std::runtime_error on a file error.
  void dropRowsAfter(double t);
  /// Column names, in order.
  const std::vector<std::string>& columns() const { return columns_; }
  /// Path of the file.
  const std::string& path() const { return path_; }

 private:
  void openForAppend();

  std::string path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
};

}  // namespace slamsph::app
