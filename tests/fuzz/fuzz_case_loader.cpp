/// @file fuzz_case_loader.cpp
/// libFuzzer target over the case loader (slamsph::app::parseCase), run by
/// scripts/fuzz-case-loader (docs/fuzzing.md).
///
/// An input is the text of a case file, loaded as `case.toml` of a scratch folder that holds
/// copies of the CSV files of the seed cases (tests/data/*.csv, cases/data/*.csv in data/). Two
/// kinds of comment line of the input are also used, as in tests/data/bad_cases/:
/// * `# set: KEY=VALUE`: applied as a `--set` override;
/// * `# csv: TEXT`: one line of the scratch file `fuzz.csv` (rewritten for every input), so that
///   `polygon_csv = "fuzz.csv"` or `velocity_csv = "fuzz.csv"` fuzzes the CSV readers too.
/// A CaseError is the expected answer to a bad input; anything else that escapes, a crash, a
/// hang or a sanitizer report is a finding. A case that loads must also survive the round trip
/// through resolvedCaseToml: the resolved text loads again and resolves to the same text.
/// With SLAMSPH_FUZZ_VERBOSE=1 in the environment, each input's outcome is printed (for checking
/// what the seeds of tests/fuzz/corpus/ reach: `fuzz_case_loader FILE...`).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "apps/case/CaseError.hpp"
#include "apps/case/CaseLoader.hpp"

namespace {

/// At most this many `# set:` lines of one input are applied.
constexpr std::size_t kMaxOverrides = 16;
/// The scratch CSV file that `# csv:` lines write.
constexpr std::string_view kFuzzCsv = "fuzz.csv";

/// The scratch folder that stands for the case file's directory; removed at exit.
std::filesystem::path& scratchDir() {
  static std::filesystem::path dir;
  return dir;
}

/// Removes the scratch folder (at exit; a crashed run leaves it in $TMPDIR).
void removeScratchDir() {
  std::error_code error;
  if (!scratchDir().empty()) std::filesystem::remove_all(scratchDir(), error);
}

/// Copies the `*.csv` files of `from` (below the source tree) into `to`.
void copyCsvFiles(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::create_directories(to);
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(from, error)) {
    if (entry.path().extension() != ".csv") continue;
    std::filesystem::copy_file(entry.path(), to / entry.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
}

/// Makes a fresh scratch folder below the temp directory ($TMPDIR) with the seeds' CSV files, so
/// that relative CSV paths resolve inside it and never into the repository.
std::string makeCasePath() {
  std::string templ =
      (std::filesystem::temp_directory_path() / "slamsph-fuzz-case.XXXXXX").string();
  if (mkdtemp(templ.data()) == nullptr) {
    std::perror("fuzz_case_loader: mkdtemp");
    std::abort();
  }
  scratchDir() = templ;
  std::atexit(removeScratchDir);
  const std::filesystem::path source(SLAMSPH_SOURCE_DIR);
  copyCsvFiles(source / "tests/data", scratchDir());
  copyCsvFiles(source / "cases/data", scratchDir() / "data");
  return (scratchDir() / "case.toml").string();
}

/// The path that stands for the case file in every call (errors, relative CSV paths).
const std::string& casePath() {
  static const std::string path = makeCasePath();
  return path;
}

/// What an input asks for besides its TOML text.
struct CommentDirectives {
  std::vector<std::string> overrides;  ///< values of its `# set:` lines (at most kMaxOverrides)
  std::string csv;                     ///< its `# csv:` lines, one per line
};

/// The value after `tag` when `line` starts with it (leading blanks and a trailing CR trimmed).
bool readTag(std::string_view line, std::string_view tag, std::string_view& value) {
  if (!line.starts_with(tag)) return false;
  value = line.substr(tag.size());
  while (!value.empty() && value.front() == ' ')
    value.remove_prefix(1);
  while (!value.empty() && value.back() == '\r')
    value.remove_suffix(1);
  return true;
}

/// The `# set:` and `# csv:` lines of `text`.
CommentDirectives directivesOf(std::string_view text) {
  CommentDirectives directives;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    std::string_view value;
    if (readTag(line, "# set:", value) && directives.overrides.size() < kMaxOverrides) {
      directives.overrides.emplace_back(value);
    } else if (readTag(line, "# csv:", value)) {
      directives.csv.append(value).push_back('\n');
    }
  }
  return directives;
}

/// True when SLAMSPH_FUZZ_VERBOSE is set to something other than 0.
bool verbose() {
  static const bool on = [] {
    const char* value = std::getenv("SLAMSPH_FUZZ_VERBOSE");
    return value != nullptr && std::string_view(value) != "0";
  }();
  return on;
}

/// Writes `text` as the scratch file `fuzz.csv`.
void writeFuzzCsv(const std::string& text) {
  std::ofstream file(scratchDir() / kFuzzCsv, std::ios::binary | std::ios::trunc);
  file << text;
}

/// Reports a broken round trip with both texts and stops the fuzzer (a finding).
[[noreturn]] void failRoundTrip(const std::string& what, const std::string& first,
                                const std::string& second) {
  std::fprintf(stderr,
               "fuzz_case_loader: round trip: %s\n--- resolved ---\n%s\n--- again ---\n%s\n",
               what.c_str(), first.c_str(), second.c_str());
  std::abort();
}

/// A case that loaded: its resolved text must load again, without overrides, to the same text.
void checkRoundTrip(const slamsph::app::CaseConfig& config) {
  const std::string resolved = slamsph::app::resolvedCaseToml(config);
  std::string again;
  try {
    again = slamsph::app::resolvedCaseToml(slamsph::app::parseCase(resolved, casePath(), {}));
  } catch (const slamsph::app::CaseError& error) {
    failRoundTrip(std::string("the resolved case does not load: ") + error.what(), resolved, "");
  }
  if (again != resolved) failRoundTrip("the resolved case resolves differently", resolved, again);
}

}  // namespace

/// libFuzzer's set-up hook: makes the scratch folder before the first input.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  casePath();
  return 0;
}

/// libFuzzer's entry point: loads `data` as a case file; see the file comment.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const CommentDirectives directives = directivesOf(text);
  writeFuzzCsv(directives.csv);
  slamsph::app::CaseConfig config;
  try {
    config = slamsph::app::parseCase(text, casePath(), directives.overrides);
  } catch (const slamsph::app::CaseError& error) {
    if (verbose()) std::fprintf(stderr, "fuzz_case_loader: rejected: %s\n", error.what());
    return 0;  // a rejected case: the expected answer to a bad input
  }
  checkRoundTrip(config);
  if (verbose()) std::fprintf(stderr, "fuzz_case_loader: loaded \"%s\"\n", config.name.c_str());
  return 0;
}
