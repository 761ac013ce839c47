#pragma once
/// @file StudyFile.hpp
/// Reads and validates a study file (`slamsph study STUDY.toml`, docs/study-format.md): the
/// case, the `[set]` overrides of every run and the `[grid]` whose Cartesian product gives the
/// variants.

#include <cstddef>
#include <string>
#include <vector>

#include "apps/case/CaseError.hpp"

namespace slamsph::app {

/// One value of a `[set]` or `[grid]` entry.
struct StudyValue {
  std::string toml;     ///< as a `--set` value: `0.004`, `3`, `true`, `"text"` (quoted)
  std::string json;     ///< as a JSON value: `0.004`, `3`, `true`, `"text"`
  std::string display;  ///< in folder names and study.csv: `0.004`, `3`, `true`, `text`
  int line = 0;         ///< 1-based line in the study file
};

/// One `[set]` entry: a key given to every run.
struct StudySetting {
  std::string key;   ///< dotted case key, e.g. `time.end_s`
  StudyValue value;  ///< its value
};

/// One `[grid]` entry: a case key and the values it takes.
struct StudyAxis {
  std::string key;                 ///< dotted case key, e.g. `fluid.h0_m`
  std::vector<StudyValue> values;  ///< in file order, at least one
  int line = 0;                    ///< line of the key in the study file
};

/// One point of the grid: what one run is given.
struct StudyVariant {
  std::size_t index = 0;               ///< position in grid order (last key varies fastest)
  std::vector<std::size_t> choice;     ///< index of the value of each axis
  std::vector<std::string> overrides;  ///< `key=value` for `--set`: `[set]`, then the grid's
  std::string folder;                  ///< run folder name, `<index>_<key>=<value>_...`
  std::string resolved_case;           ///< resolvedCaseToml of the case with the overrides
};

/// A validated study file.
struct StudySpec {
  std::string file;                    ///< study file path, as given
  std::string name;                    ///< `study.name`
  std::string case_path;               ///< `study.case`, made absolute
  std::string out_dir;                 ///< `study.out_dir`, default `out/studies/<name>`
  int jobs = 1;                        ///< `study.jobs`: runs side by side
  std::vector<std::string> metrics;    ///< `study.metrics`: argv run after each run (may be empty)
  std::vector<StudySetting> settings;  ///< `[set]`, in file order
  std::vector<StudyAxis> axes;         ///< `[grid]`, in file order
  std::vector<StudyVariant> variants;  ///< the Cartesian product of the axes, in grid order
};

/// Loads the study file `path`, and the case with the overrides of every variant (loadCase), so
/// that a bad key or value anywhere fails before any run starts. Throws CaseError with the study
/// file's line for an unreadable file, TOML syntax, unknown keys, wrong types, out-of-range
/// values and overrides the case rejects; an error in the case file itself keeps the case's
/// location, and names the variant.
StudySpec loadStudy(const std::string& path);

/// `text` with each character other than [A-Za-z0-9._=-] replaced by '_' (a safe folder name).
std::string safeFolderName(const std::string& text);

}  // namespace slamsph::app
