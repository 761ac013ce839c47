/// @file test_csv_writer.cpp
/// CsvWriter: header, exact %.17g values, rows on disk after every row(), append mode.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/io/CsvWriter.hpp"

namespace fs = std::filesystem;
using slamsph::app::CsvWriter;

namespace {

std::string scratchFile(const std::string& name) {
  const fs::path dir = fs::path(SLAMSPH_TEST_TMP) / "csv_writer";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  fs::remove(path);
  return path.string();
}

/// Reads the file through a separate stream, as another process would.
std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line))
    out.push_back(line);
  return out;
}

std::vector<double> parseRow(const std::string& line) {
  std::vector<double> values;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
    values.push_back(std::strtod(cell.c_str(), nullptr));
  return values;
}

}  // namespace

TEST(CsvWriter, HeaderAndExactValuesAreOnDiskAfterEveryRow) {
  const std::string path = scratchFile("exact.csv");
  CsvWriter csv(path, {"t_s", "fx_n", "fy_n"});
  EXPECT_EQ(lines(path), std::vector<std::string>{"t_s,fx_n,fy_n"});  // header flushed at once

  const std::vector<double> r1 = {1.0 / 3.0, -0.0, 6.02214076e23};
  csv.row(r1);
  std::vector<std::string> text = lines(path);  // still open: the row must already be there
  ASSERT_EQ(text.size(), 2u);
  const std::vector<double> back = parseRow(text[1]);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i], r1[i]);  // exact: %.17g round-trips a double
  }
  EXPECT_TRUE(std::signbit(back[1]));  // -0.0 keeps its sign

  csv.row({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()});
  text = lines(path);
  ASSERT_EQ(text.size(), 3u);
  EXPECT_EQ(text[2], "nan,inf,-inf");
}

TEST(CsvWriter, WrongRowSizeAndBadHeaderAreRejected) {
  const std::string path = scratchFile("bad.csv");
  CsvWriter csv(path, {"a", "b"});
  EXPECT_THROW(csv.row({1.0}), std::invalid_argument);
  EXPECT_THROW(csv.row({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(scratchFile("bad2.csv"), {"a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(scratchFile("bad3.csv"), std::vector<std::string>{}),
               std::invalid_argument);
  EXPECT_THROW(CsvWriter(scratchFile("no_dir") + "/x/y.csv", {"a"}), std::runtime_error);
}

TEST(CsvWriter, AppendKeepsRowsAndDropsAnIncompleteLine) {
  const std::string path = scratchFile("append.csv");
  {
    CsvWriter csv(path, {"t_s", "e_j"});
    csv.row({0.0, 1.0});
    csv.row({0.5, 2.0});
  }
  {
    std::ofstream crash(path, std::ios::app);  // what a crash in mid-write could leave
    crash << "1.0,3";
  }
  {
    CsvWriter csv(path, CsvWriter::Mode::Append);  // columns from the existing header
    EXPECT_EQ(csv.columns(), (std::vector<std::string>{"t_s", "e_j"}));
    csv.row({1.0, 4.0});
  }
  {
    CsvWriter csv(path, {"t_s", "e_j"}, CsvWriter::Mode::Append);
    csv.row({1.5, 5.0});
  }
  EXPECT_EQ(lines(path), (std::vector<std::string>{"t_s,e_j", "0,1", "0.5,2", "1,4", "1.5,5"}));
  EXPECT_THROW(CsvWriter(path, {"t_s", "other"}, CsvWriter::Mode::Append), std::runtime_error);
  EXPECT_THROW(CsvWriter(scratchFile("absent.csv"), CsvWriter::Mode::Append), std::runtime_error);

  CsvWriter fresh(path, {"t_s", "e_j"});  // Truncate starts over
  EXPECT_EQ(lines(path), std::vector<std::string>{"t_s,e_j"});
}

TEST(CsvWriter, AppendToAbsentFileWritesTheHeader) {
  const std::string path = scratchFile("append_new.csv");
  CsvWriter csv(path, {"x"}, CsvWriter::Mode::Append);
  csv.row({2.5});
  EXPECT_EQ(lines(path), (std::vector<std::string>{"x", "2.5"}));
}

TEST(CsvWriter, FileIsReadableAfterAbnormalExit) {
  // A child process writes rows and dies by abort() without closing the file; every row it
  // completed must be in the file.
  const std::string path = scratchFile("crash.csv");
  ASSERT_EXIT(
      {
        CsvWriter csv(path, {"i"});
        for (int i = 0; i < 3; ++i)
          csv.row({static_cast<double>(i)});
        std::abort();
      },
      ::testing::KilledBySignal(SIGABRT), "");
  EXPECT_EQ(lines(path), (std::vector<std::string>{"i", "0", "1", "2"}));
}
