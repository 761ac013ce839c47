/// @file CsvWriter.cpp
/// Flushed-per-row CSV output.
#include "apps/io/CsvWriter.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace slamsph::app {
namespace {

void checkHeader(const std::vector<std::string>& header) {
  if (header.empty()) throw std::invalid_argument("CsvWriter: no columns");
  for (const std::string& name : header) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument("CsvWriter: bad column name '" + name + "'");
    }
  }
}

std::string joinHeader(const std::vector<std::string>& header) {
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i > 0) line += ',';
    line += header[i];
  }
  return line + '\n';
}

std::vector<std::string> splitHeader(const std::string& line) {
  std::vector<std::string> names;
  std::stringstream in(line);
  std::string name;
  while (std::getline(in, name, ','))
    names.push_back(name);
  return names;
}

/// Contents of `path` ("" when it does not exist).
std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::FILE* openOrThrow(const std::string& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (f == nullptr) {
    throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  }
  return f;
}

void writeOrThrow(std::FILE* f, const std::string& text, const std::string& path) {
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0) {
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
}

}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header, Mode mode)
    : path_(path), columns_(header) {
  checkHeader(columns_);
  if (mode == Mode::Append && std::filesystem::exists(path_)) {
    const std::string text = readAll(path_);
    if (!text.empty()) {
      const std::string first = text.substr(0, text.find('\n'));
      if (splitHeader(first) != columns_) {
        const std::string expected = joinHeader(columns_);
        throw std::runtime_error("cannot append to " + path_ + ": its header '" + first +
                                 "' differs from '" + expected.substr(0, expected.size() - 1) +
                                 "'");
      }
      openForAppend();
      return;
    }
  }
  file_ = openOrThrow(path_, "wb");
  try {
    writeOrThrow(file_, joinHeader(columns_), path_);
  } catch (...) {
    std::fclose(file_);
    throw;
  }
}

CsvWriter::CsvWriter(const std::string& path, Mode mode) : path_(path) {
  if (mode != Mode::Append) {
    throw std::invalid_argument("CsvWriter(path, mode) needs Mode::Append (no header given)");
  }
  const std::string text = readAll(path_);
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos) {
    throw std::runtime_error("cannot append to " + path_ + ": missing or without a header line");
  }
  columns_ = splitHeader(text.substr(0, eol));
  checkHeader(columns_);
  openForAppend();
}

void CsvWriter::openForAppend() {
  // A crash can only leave a partial last line if it struck inside a write; drop it so that
  // the next row starts on a line of its own.
  const std::string text = readAll(path_);
  const std::size_t last_eol = text.rfind('\n');
  if (last_eol != std::string::npos && last_eol + 1 < text.size()) {
    std::error_code error;
    std::filesystem::resize_file(path_, last_eol + 1, error);
    if (error) throw std::runtime_error("cannot truncate " + path_ + ": " + error.message());
  }
  file_ = openOrThrow(path_, "ab");
}

void CsvWriter::dropRowsAfter(double t) {
  std::fclose(file_);
  file_ = nullptr;
  const std::string text = readAll(path_);
  std::size_t keep = text.find('\n');
  keep = keep == std::string::npos ? text.size() : keep + 1;  // the header stays
  while (keep < text.size()) {
    const std::size_t eol = text.find('\n', keep);
    const double row_t = std::strtod(text.c_str() + keep, nullptr);
    if (row_t > t || eol == std::string::npos) break;
    keep = eol + 1;
  }
  std::error_code error;
  std::filesystem::resize_file(path_, keep, error);
  if (error) throw std::runtime_error("cannot truncate " + path_ + ": " + error.message());
  file_ = openOrThrow(path_, "ab");
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      file_(std::exchange(other.file_, nullptr)) {}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("CsvWriter::row: " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns of " +
                                path_);
  }
  std::string line;
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += ',';
    const double v = values[i];
    if (std::isnan(v)) {
      line += "nan";  // printf may write "-nan"; one spelling keeps readers simple
    } else {
      std::snprintf(buf, sizeof buf, "%.17g", v);
      line += buf;
    }
  }
  line += '\n';
  writeOrThrow(file_, line, path_);
}

}  // namespace slamsph::app
