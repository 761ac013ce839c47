#pragma once
/// @file CaseLoader.hpp
/// Reads, overrides and validates a TOML case file into a CaseConfig (format: docs/case-format.md),
/// and writes a CaseConfig back as TOML.

#include <string>
#include <string_view>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/case/CaseEnums.hpp"
#include "apps/case/CaseError.hpp"

namespace slamsph::app {

/// Loads the case file `path`, applies the `--set` overrides (`key.path=value`, later ones win)
/// and validates every key. Throws CaseError on unreadable files, TOML syntax errors, unknown
/// keys, wrong types and out-of-range values. Sets CaseConfig::source_path to `path`.
CaseConfig loadCase(const std::string& path, const std::vector<std::string>& overrides);

/// As loadCase, for TOML text already in memory; `source_name` stands for the file in errors.
CaseConfig parseCase(std::string_view toml_text, const std::string& source_name,
                     const std::vector<std::string>& overrides);

/// The case as TOML text with every default written out (enums as their names); loading the
/// text again gives the same CaseConfig (except source_path).
std::string resolvedCaseToml(const CaseConfig& config);

}  // namespace slamsph::app
