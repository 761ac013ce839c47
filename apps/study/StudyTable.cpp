/// @file StudyTable.cpp
/// Text of study.csv, study.json and variant.json.
#include "apps/study/StudyTable.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include "apps/io/RunReport.hpp"

namespace slamsph::app {
namespace {

/// `text` as one CSV field: quoted (quotes doubled) when it holds a comma, quote or line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// The cells joined by ',' (each through csvField), and a line break.
std::string csvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (c > 0) line += ',';
    line += csvField(cells[c]);
  }
  line += '\n';
  return line;
}

/// Shortest text that reads back as `value` (`1234`, `0.004`, `1.5e+06`); empty when not finite.
std::string csvNumber(double value) {
  if (!std::isfinite(value)) return "";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string numberOrEmpty(const std::map<std::string, double>& values, const std::string& key) {
  const auto found = values.find(key);
  return found == values.end() ? "" : csvNumber(found->second);
}

std::string jsonStrings(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : ", ") + jsonQuote(items[i]);
  return out + "]";
}

}  // namespace

std::vector<std::string> studyRunColumns() {
  return {"particles",        "steps", "wall_s", "particle_steps_per_s", "pair_interactions_per_s",
          "peak_memory_bytes"};
}

std::string studyCsv(const StudySpec& spec, const std::vector<StudyRow>& rows) {
  std::vector<std::string> header{"index"};
  for (const StudyAxis& axis : spec.axes)
    header.push_back(axis.key);
  header.push_back("status");
  const std::vector<std::string> run_columns = studyRunColumns();
  for (const std::string& column : run_columns)
    header.push_back(column);
  const std::set<std::string> fixed(header.begin(), header.end());
  std::set<std::string> metric_keys;
  for (const StudyRow& row : rows)
    for (const auto& entry : row.metrics)
      metric_keys.insert(entry.first);
  for (const std::string& key : metric_keys)
    header.push_back(fixed.count(key) ? "metrics." + key : key);

  std::string out = csvLine(header);
  for (std::size_t r = 0; r < rows.size() && r < spec.variants.size(); ++r) {
    const StudyVariant& variant = spec.variants[r];
    const StudyRow& row = rows[r];
    std::vector<std::string> cells{std::to_string(variant.index)};
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      cells.push_back(spec.axes[a].values[variant.choice[a]].display);
    cells.push_back(row.status);
    for (const std::string& column : run_columns)
      cells.push_back(numberOrEmpty(row.run, column));
    for (const std::string& key : metric_keys)
      cells.push_back(numberOrEmpty(row.metrics, key));
    out += csvLine(cells);
  }
  return out;
}

std::string studyJson(const StudySpec& spec, int jobs, int threads) {
  std::string out = "{\n";
  std::error_code error;
  const std::filesystem::path file = std::filesystem::absolute(spec.file, error);
  out += "  \"study_file\": " + jsonQuote((error ? spec.file : file.lexically_normal().string())) +
         ",\n";
  out += "  \"name\": " + jsonQuote(spec.name) + ",\n";
  out += "  \"case\": " + jsonQuote(spec.case_path) + ",\n";
  out += "  \"out_dir\": " + jsonQuote(spec.out_dir) + ",\n";
  out += "  \"jobs\": " + std::to_string(jobs) + ",\n";
  out += "  \"threads_per_run\": " + std::to_string(threads) + ",\n";
  out += "  \"metrics\": " + jsonStrings(spec.metrics) + ",\n";
  out += "  \"set\": {";
  for (std::size_t i = 0; i < spec.settings.size(); ++i) {
    out += (i == 0 ? "\n    " : ",\n    ") + jsonQuote(spec.settings[i].key) + ": " +
           spec.settings[i].value.json;
  }
  out += spec.settings.empty() ? "},\n" : "\n  },\n";
  out += "  \"grid\": {";
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    out += (a == 0 ? "\n    " : ",\n    ") + jsonQuote(spec.axes[a].key) + ": [";
    for (std::size_t v = 0; v < spec.axes[a].values.size(); ++v)
      out += (v == 0 ? "" : ", ") + spec.axes[a].values[v].json;
    out += "]";
  }
  out += "\n  },\n";
  out += "  \"variants\": [";
  for (std::size_t i = 0; i < spec.variants.size(); ++i) {
    const StudyVariant& variant = spec.variants[i];
    out += (i == 0 ? "\n    " : ",\n    ");
    out += "{\"index\": " + std::to_string(variant.index) +
           ", \"folder\": " + jsonQuote("runs/" + variant.folder) +
           ", \"overrides\": " + jsonStrings(variant.overrides) + "}";
  }
  out += spec.variants.empty() ? "]\n" : "\n  ]\n";
  return out + "}\n";
}

std::string variantJson(const StudySpec& spec, const StudyVariant& variant) {
  std::string out = "{\n";
  out += "  \"case\": " + jsonQuote(spec.case_path) + ",\n";
  out += "  \"overrides\": " + jsonStrings(variant.overrides) + "\n";
  return out + "}\n";
}

}  // namespace slamsph::app
