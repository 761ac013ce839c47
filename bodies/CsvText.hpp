#pragma once
/// @file CsvText.hpp
/// The text of the numeric CSV files a case points at (hull polygons, velocity series) and of
/// `--set` values: blanks trimmed, comma-separated fields, whole-field numbers. In the lowest
/// layer so that every reader shares one spelling of these rules.

#include <charconv>
#include <string_view>
#include <system_error>
#include <vector>

namespace slamsph::bodies {

/// `text` without leading and trailing blanks (spaces, tabs, CR).
inline std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// The comma-separated fields of a line, each trimmed.
inline std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

/// Parses the whole of `field` (trimmed; a leading '+' allowed) as a double; false if it is not
/// a number.
inline bool parseNumber(std::string_view field, double& value) {
  field = trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  return ec == std::errc() && end == field.data() + field.size();
}

}  // namespace slamsph::bodies
