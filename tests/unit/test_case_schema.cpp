/// The case-file schema (apps/case/CaseSchema.cpp) against what it drives: every range it
/// states is enforced by the loader, every default survives writing and reading back, and the
/// key tables of docs/case-format.md are the ones it generates (run with SLAMSPH_UPDATE_DOCS=1
/// to rewrite them after changing a key).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/case/CaseError.hpp"
#include "apps/case/CaseLoader.hpp"
#include "apps/case/CaseSchema.hpp"
#include "apps/case/CaseWriter.hpp"

using namespace slamsph::app;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A loadable case with a body and a sensor, and its text (its CSV files are beside it).
const std::string kValidCase = std::string(SLAMSPH_SOURCE_DIR) + "/tests/data/valid_case.toml";
std::string validCase() {
  return readText(kValidCase);
}

/// A value just outside `r` (each kind has one).
double outside(const Range& r) {
  switch (r.kind) {
    case Range::Kind::Positive:
      return 0.0;
    case Range::Kind::NonNegative:
      return -1.0;
    case Range::Kind::Above:
    case Range::Kind::OpenClosed:
      return r.lo;
    case Range::Kind::AtLeast:
      return r.lo - 1.0;
    case Range::Kind::Closed:
    case Range::Kind::Open:
      return r.hi + (r.kind == Range::Kind::Closed ? 1.0 : 0.0);
    case Range::Kind::Any:
      break;
  }
  return 0.0;
}

/// Every ranged key of `keys`: a value outside its range is refused, naming section.key, and
/// a value inside (the default) is accepted.
template <class S>
void expectRangesEnforced(const std::string& section, const std::vector<Key<S>>& keys) {
  const std::string text = validCase();
  for (const Key<S>& k : keys) {
    if (!k.range || k.range->kind == Range::Kind::Any) continue;
    const double bad = outside(*k.range);
    const std::string value =
        k.type == "integer" ? std::to_string(static_cast<long>(bad)) : formatTomlNumber(bad);
    const std::string path = section + "." + k.name;
    try {
      parseCase(text, kValidCase, {path + "=" + value});
      ADD_FAILURE() << path << " = " << value << " was accepted; its range is " << k.allowed;
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(parseCase(text, kValidCase, {path + "=" + k.value(S{})})) << path;
  }
}

}  // namespace

TEST(CaseSchema, EveryStatedRangeIsEnforcedByTheLoader) {
  expectRangesEnforced("fluid", fluidKeys());
  expectRangesEnforced("physics", physicsKeys());
  expectRangesEnforced("tank", tankKeys());
  expectRangesEnforced("time", timeKeys());
  expectRangesEnforced("neighbours", neighbourKeys());
  expectRangesEnforced("loads", loadsKeys());
  expectRangesEnforced("output", outputKeys());
  expectRangesEnforced("run", runKeys());
}

TEST(CaseSchema, ResolvedCaseReadsBackToTheSameText) {
  // The writer and the reader are driven by the same rows: resolve, read, resolve again.
  // The valid case plus a refinement zone, so that every table of the schema is in it.
  const std::string text =
      validCase() + "\n[[refinement]]\nzone = \"hull_band\"\nh_m = 0.004\nband_m = 0.02\n";
  const CaseConfig a = parseCase(text, kValidCase, {});
  const std::string once = resolvedCaseToml(a);
  const std::string twice = resolvedCaseToml(parseCase(once, "resolved.toml", {}));
  EXPECT_EQ(once, twice);
  for (const SchemaTable& t : schemaTables()) {
    const bool table = once.find("\n[" + t.name + "]\n") != std::string::npos;
    const bool array = once.find("\n[[" + t.name + "]]\n") != std::string::npos;
    EXPECT_TRUE(table || array) << t.name;
  }
}

TEST(CaseSchema, DocsKeyTablesAreGeneratedFromTheSchema) {
  const std::string path = std::string(SLAMSPH_SOURCE_DIR) + "/docs/case-format.md";
  std::string doc = readText(path);
  const bool update = std::getenv("SLAMSPH_UPDATE_DOCS") != nullptr;
  for (const SchemaTable& t : schemaTables()) {
    const std::string begin = "<!-- keys:" + t.name + " -->\n", end = "<!-- /keys -->";
    const std::size_t a = doc.find(begin);
    ASSERT_NE(a, std::string::npos) << path << " has no " << begin;
    const std::size_t from = a + begin.size(), to = doc.find(end, from);
    ASSERT_NE(to, std::string::npos) << path << ": " << begin << " is not closed";
    const std::string expected = kKeyTableHeader + t.rows;
    if (update) {
      doc.replace(from, to - from, expected);
    } else {
      EXPECT_EQ(doc.substr(from, to - from), expected)
          << "the [" << t.name << "] table of docs/case-format.md is not the schema's: "
          << "regenerate it with SLAMSPH_UPDATE_DOCS=1 build/bin/test_case_schema";
    }
  }
  if (update) std::ofstream(path) << doc;
}
