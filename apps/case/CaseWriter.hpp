#pragma once
/// @file CaseWriter.hpp
/// TOML spelling of case values, shared by the case writer (resolvedCaseToml, declared in
/// CaseLoader.hpp and defined in CaseWriter.cpp) and the loader's error messages.

#include <string>
#include <string_view>

namespace slamsph::app {

/// Shortest text that reads back as the same double, always a TOML float (`1.0`, `2.5e-07`).
std::string formatTomlNumber(double value);

/// `text` as a TOML basic string: in double quotes, with escapes.
std::string tomlQuoted(std::string_view text);

}  // namespace slamsph::app
