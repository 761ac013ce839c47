/// @file test_field_writer.cpp
/// FieldWriter: HDF5 snapshots read back bit for bit, the XDMF index, append and drop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/io/FieldWriter.hpp"
#include "tests/common/TextFile.hpp"

namespace fs = std::filesystem;
using slamsph::app::FieldView;
using slamsph::app::FieldWriter;
using slamsph::test::readText;

namespace {

/// Fresh, empty scratch directory for one test.
std::string scratchDir(const std::string& name) {
  const fs::path dir = fs::path(SLAMSPH_TEST_TMP) / "field_writer" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::size_t countOccurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t pos = text.find(what); pos != std::string::npos;
       pos = text.find(what, pos + what.size())) {
    ++count;
  }
  return count;
}

/// Arrays of one synthetic snapshot, filled with values that stress a lossy round trip:
/// values not representable in float32, a subnormal, -0.0, infinities, a NaN, int64 extremes.
struct Arrays {
  std::vector<double> x, y, vx, vy, rho, p, h, m;
  std::vector<std::int64_t> id;

  Arrays(std::size_t n, int seed) {
    for (std::size_t i = 0; i < n; ++i) {
      const double s = static_cast<double>(seed) + 0.1 * static_cast<double>(i);
      x.push_back(std::sqrt(2.0) * s);
      y.push_back(-1.0 / 3.0 * s);
      vx.push_back(std::exp(-s));
      vy.push_back(std::sin(s));
      rho.push_back(1000.0 + 1e-12 * s);
      p.push_back(9.81 * 1000.0 * s);
      h.push_back(0.006 * (1.0 + 1e-15 * s));
      m.push_back(0.0236 + s * 1e-9);
      id.push_back(static_cast<std::int64_t>(1000 * seed + static_cast<int>(i)));
    }
    if (n >= 4) {
      vx[0] = std::numeric_limits<double>::denorm_min();
      vy[1] = -0.0;
      p[2] = std::numeric_limits<double>::infinity();
      p[3] = std::numeric_limits<double>::quiet_NaN();
      id[0] = std::numeric_limits<std::int64_t>::min();
      id[1] = std::numeric_limits<std::int64_t>::max();
    }
  }

  FieldView view() const {
    return FieldView{x.size(),   x.data(), y.data(), vx.data(), vy.data(),
                     rho.data(), p.data(), h.data(), m.data(),  id.data()};
  }
};

/// Bit-for-bit equality (NaN == NaN, -0.0 != +0.0), as a lossless writer must give.
template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectSnapshot(const std::string& h5, const std::string& group, const Arrays& a) {
  using slamsph::app::readDoubleDataset;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "x"), a.x)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "y"), a.y)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "vx"), a.vx)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "vy"), a.vy)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "rho"), a.rho)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "p"), a.p)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "h"), a.h)) << group;
  EXPECT_TRUE(sameBits(readDoubleDataset(h5, group, "mass"), a.m)) << group;
  EXPECT_TRUE(sameBits(slamsph::app::readIntDataset(h5, group, "id"), a.id)) << group;
}

/// Whether python3's XML parser accepts the file (the check is skipped without python3).
bool xmlWellFormed(const std::string& path) {
  const std::string cmd =
      "python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' '" + path + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

TEST(FieldWriter, ThreeSnapshotsRoundTripBitForBit) {
  const std::string dir = scratchDir("round_trip");
  const Arrays a0(7, 1), a1(5, 2), a2(9, 3);
  const double times[] = {0.0, 1.0 / 3.0, 0.1 + 0.2};  // times with inexact decimal forms
  {
    FieldWriter writer(dir);
    writer.write(times[0], a0.view());
    writer.write(times[1], a1.view());
    writer.write(times[2], a2.view());
    EXPECT_EQ(writer.snapshotCount(), 3u);
  }
  const std::string h5 = dir + "/fields.h5";
  const std::vector<std::string> names = slamsph::app::listSnapshots(h5);
  ASSERT_EQ(names, (std::vector<std::string>{"snap_000000", "snap_000001", "snap_000002"}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(slamsph::app::snapshotTime(h5, names[k]), times[k]);  // exact: stored as float64
  }
  EXPECT_EQ(slamsph::app::snapshotTime(h5, "/snap_000001"), times[1]);  // leading '/' accepted
  expectSnapshot(h5, names[0], a0);
  expectSnapshot(h5, names[1], a1);
  expectSnapshot(h5, "/" + names[2], a2);
}

TEST(FieldWriter, ReadableWhileWriterIsOpen) {
  const std::string dir = scratchDir("while_open");
  const Arrays a(6, 4);
  FieldWriter writer(dir);
  writer.write(0.5, a.view());
  EXPECT_EQ(slamsph::app::listSnapshots(writer.h5Path()).size(), 1u);
  expectSnapshot(writer.h5Path(), "snap_000000", a);
}

TEST(FieldWriter, XdmfIndexesEverySnapshot) {
  const std::string dir = scratchDir("xdmf");
  const Arrays a(4, 5);
  FieldWriter writer(dir);
  const std::string xdmf = dir + "/fields.xdmf";
  ASSERT_TRUE(fs::exists(xdmf));  // written at once, with no grid
  EXPECT_EQ(countOccurrences(readText(xdmf), "<Grid Name=\"snap_"), 0u);
  for (int k = 0; k < 3; ++k)
    writer.write(0.25 * k, a.view());

  const std::string text = readText(xdmf);
  EXPECT_EQ(countOccurrences(text, "<Grid Name=\"snap_"), 3u);
  EXPECT_EQ(countOccurrences(text, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(countOccurrences(text, "TopologyType=\"Polyvertex\" NumberOfElements=\"4\""), 3u);
  EXPECT_EQ(countOccurrences(text, "<Time Value="), 3u);
  for (const char* item : {"x", "y", "vx", "vy", "rho", "p", "h", "mass", "id"}) {
    EXPECT_EQ(countOccurrences(text, std::string("fields.h5:/snap_000002/") + item + "<"), 1u)
        << item;
  }
  for (const char* name : {"vx", "vy", "rho", "p", "h", "mass", "id"}) {
    EXPECT_EQ(countOccurrences(text, std::string("<Attribute Name=\"") + name + "\""), 3u) << name;
  }
  EXPECT_TRUE(xmlWellFormed(xdmf));
  for (const auto& entry : fs::directory_iterator(dir)) {  // the temporary file was renamed
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(FieldWriter, AppendContinuesNumberingAndKeepsOldSnapshots) {
  const std::string dir = scratchDir("append");
  const Arrays a0(5, 6), a1(5, 7), a2(8, 8);
  {
    FieldWriter writer(dir);
    writer.write(0.1, a0.view());
    writer.write(0.2, a1.view());
  }
  {
    FieldWriter writer(dir, FieldWriter::Mode::Append);
    EXPECT_EQ(writer.snapshotCount(), 2u);
    writer.write(0.3, a2.view());
  }
  const std::string h5 = dir + "/fields.h5";
  const std::vector<std::string> names = slamsph::app::listSnapshots(h5);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[2], "snap_000002");
  expectSnapshot(h5, names[0], a0);
  expectSnapshot(h5, names[1], a1);
  expectSnapshot(h5, names[2], a2);
  EXPECT_EQ(slamsph::app::snapshotTime(h5, names[2]), 0.3);  // exact: stored as float64
  const std::string text = readText(dir + "/fields.xdmf");
  EXPECT_EQ(countOccurrences(text, "<Grid Name=\"snap_"), 3u);  // the index covers old ones too
  EXPECT_EQ(countOccurrences(text, "NumberOfElements=\"5\""), 2u);
  EXPECT_EQ(countOccurrences(text, "NumberOfElements=\"8\""), 1u);
  EXPECT_TRUE(xmlWellFormed(dir + "/fields.xdmf"));

  FieldWriter fresh(dir);  // Truncate discards everything
  EXPECT_EQ(fresh.snapshotCount(), 0u);
  EXPECT_TRUE(slamsph::app::listSnapshots(h5).empty());
}

TEST(FieldWriter, AppendWithoutFileStartsAtZero) {
  const std::string dir = scratchDir("append_new");
  FieldWriter writer(dir, FieldWriter::Mode::Append);
  const Arrays a(3, 9);
  writer.write(1.0, a.view());
  EXPECT_EQ(slamsph::app::listSnapshots(writer.h5Path()), std::vector<std::string>{"snap_000000"});
}

TEST(FieldWriter, DropSnapshotsAfterRemovesLaterOnesAndRenumbers) {
  const std::string dir = scratchDir("drop");
  const Arrays a(4, 10), b(6, 11);
  FieldWriter writer(dir);
  for (int k = 0; k < 4; ++k)
    writer.write(0.1 * k, a.view());
  writer.dropSnapshotsAfter(0.15);  // keeps t = 0 and 0.1
  EXPECT_EQ(writer.snapshotCount(), 2u);
  writer.write(0.2, b.view());
  const std::vector<std::string> names = slamsph::app::listSnapshots(writer.h5Path());
  ASSERT_EQ(names, (std::vector<std::string>{"snap_000000", "snap_000001", "snap_000002"}));
  expectSnapshot(writer.h5Path(), names[2], b);
  EXPECT_EQ(countOccurrences(readText(writer.xdmfPath()), "<Grid Name=\"snap_"), 3u);
}

TEST(FieldWriter, EmptySnapshotIsAllowed) {
  const std::string dir = scratchDir("empty");
  FieldWriter writer(dir);
  writer.write(0.0, FieldView{});
  EXPECT_TRUE(slamsph::app::readDoubleDataset(writer.h5Path(), "snap_000000", "x").empty());
  EXPECT_TRUE(slamsph::app::readIntDataset(writer.h5Path(), "snap_000000", "id").empty());
}

TEST(FieldWriter, ErrorsNameThePath) {
  const std::string missing = scratchDir("errors") + "/no/such/dir";
  try {
    FieldWriter writer(missing);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string not_h5 = missing + "/fields.h5";
  EXPECT_THROW(slamsph::app::listSnapshots(not_h5), std::runtime_error);
  const std::string dir = scratchDir("errors2");
  FieldWriter writer(dir);
  writer.write(0.0, Arrays(2, 1).view());
  EXPECT_THROW(slamsph::app::readDoubleDataset(writer.h5Path(), "snap_000000", "nope"),
               std::runtime_error);
  EXPECT_THROW(slamsph::app::snapshotTime(writer.h5Path(), "snap_000009"), std::runtime_error);
  const Arrays arrays(2, 1);
  FieldView null_view = arrays.view();
  null_view.rho = nullptr;
  EXPECT_THROW(writer.write(1.0, null_view), std::invalid_argument);
  EXPECT_EQ(writer.snapshotCount(), 1u);  // the rejected snapshot left nothing behind
}
