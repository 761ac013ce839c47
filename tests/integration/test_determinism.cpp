/// Determinism: 1 and 2 threads give bit-identical fields.h5 datasets.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "apps/io/FieldWriter.hpp"

namespace {
std::string runCase(int threads, const std::string& name, const std::string& extra = "") {
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/determinism_" + name;
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(SLAMSPH_BIN) + " run " + SLAMSPH_SOURCE_DIR +
                          "/cases/dambreak_small.toml --quiet --threads " +
                          std::to_string(threads) + " --out " + out +
                          " --set fluid.h0_m=0.01 --set time.end_s=0.05"
                          " --set output.fields_every_s=0.025"
                          " --set neighbours.sort_every=2" +  // reorders often: the hardest case
                          extra;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out + "/fields.h5";
}

void expectBitIdentical(const std::string& a, const std::string& b) {
  const auto snaps = slamsph::app::listSnapshots(a);
  ASSERT_EQ(snaps, slamsph::app::listSnapshots(b));
  ASSERT_GE(snaps.size(), 3u);
  for (const std::string& s : snaps) {
    for (const char* name : {"x", "y", "vx", "vy", "rho", "p", "h", "mass"}) {
      const auto da = slamsph::app::readDoubleDataset(a, s, name);
      const auto db = slamsph::app::readDoubleDataset(b, s, name);
      ASSERT_EQ(da.size(), db.size());
      for (std::size_t k = 0; k < da.size(); ++k) {
        ASSERT_EQ(da[k], db[k]) << s << "/" << name << "[" << k << "]";  // bit-identical
      }
    }
    EXPECT_EQ(slamsph::app::readIntDataset(a, s, "id"), slamsph::app::readIntDataset(b, s, "id"));
  }
  // The run did move: the last snapshot differs from the first.
  EXPECT_NE(slamsph::app::readDoubleDataset(a, snaps.front(), "x"),
            slamsph::app::readDoubleDataset(a, snaps.back(), "x"));
}
}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalFields) {
  expectBitIdentical(runCase(1, "t1"), runCase(2, "t2"));
}

TEST(Determinism, ParticleShiftingIsBitIdenticalOnOneAndTwoThreads) {
  // The shift pass has its own reductions (the fastest speed, the per-row sums).
  const std::string shift = " --set physics.particle_shifting=\"lind2012\"";
  expectBitIdentical(runCase(1, "shift_t1", shift), runCase(2, "shift_t2", shift));
}

TEST(Determinism, SymplecticSchemeIsBitIdenticalOnOneAndTwoThreads) {
  // The other integrator: its corrector is one more loop over the rows, and the step factor
  // changes the list's look-ahead.
  const std::string sym = " --set time.integrator=\"symplectic\" --set time.cfl=0.4";
  expectBitIdentical(runCase(1, "sym_t1", sym), runCase(2, "sym_t2", sym));
}
