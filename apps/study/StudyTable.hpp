#pragma once
/// @file StudyTable.hpp
/// The files a study writes: study.csv (one row per variant), study.json (the resolved study)
/// and each run folder's variant.json (docs/study-format.md).

#include <map>
#include <string>
#include <vector>

#include "apps/study/StudyFile.hpp"

namespace slamsph::app {

/// What study.csv shows of one variant.
struct StudyRow {
  std::string status = "pending";         ///< pending, running, completed, failed, interrupted
  std::map<std::string, double> run;      ///< numeric fields of the run's run.json
  std::map<std::string, double> metrics;  ///< numeric leaves of its metrics.json, flattened
};

/// The run.json fields that become study.csv columns, after the status.
std::vector<std::string> studyRunColumns();

/// study.csv: a header, then one row per variant in grid order: index, each grid key, status,
/// studyRunColumns(), then the sorted union of the metrics keys (empty cells where missing).
/// `rows` has one entry per variant.
std::string studyCsv(const StudySpec& spec, const std::vector<StudyRow>& rows);

/// study.json: the study file's resolved content (absolute case path, output folder, jobs,
/// threads per run, metrics command, [set], [grid] and every variant with its folder and
/// overrides).
std::string studyJson(const StudySpec& spec, int jobs, int threads);

/// variant.json of a run folder: the case and the overrides of `variant`. A folder whose
/// variant.json has this exact text holds this variant.
std::string variantJson(const StudySpec& spec, const StudyVariant& variant);

}  // namespace slamsph::app
