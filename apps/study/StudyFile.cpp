/// @file StudyFile.cpp
/// Study-file reading: [study] through TableReader (as a case table), [set] and [grid] walked
/// in file order, then every variant's overrides checked by loading the case.
#include "apps/study/StudyFile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include <toml++/toml.h>

#include "apps/case/CaseLoader.hpp"
#include "apps/case/CaseWriter.hpp"
#include "apps/case/TableReader.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/TextUtil.hpp"

namespace slamsph::app {
namespace {

/// More variants than this is taken for a mistake (each one is a run).
constexpr std::size_t kMaxVariants = 10000;
/// Run folder names are cut to this length (the index prefix keeps them unique).
constexpr std::size_t kMaxFolderName = 200;

/// A leaf of [set] or [grid] with its dotted key below that table.
struct Entry {
  std::string key;
  const toml::node* node = nullptr;
};

int lineOf(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

/// The leaves of `table` (sub-tables walked, keys joined with '.'), in file order.
void collectEntries(const toml::table& table, const std::string& prefix, std::vector<Entry>& out) {
  for (const auto& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      collectEntries(*sub, path, out);
    } else {
      out.push_back({path, &node});
    }
  }
}

std::vector<Entry> entriesInFileOrder(const toml::table* table) {
  std::vector<Entry> entries;
  if (!table) return entries;
  collectEntries(*table, "", entries);
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const auto& pa = a.node->source().begin;
    const auto& pb = b.node->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return entries;
}

[[noreturn]] void failAt(const std::string& file, const toml::node& node, const std::string& key,
                         const std::string& message) {
  throw CaseError({file, lineOf(node), key, message});
}

/// The TOML type and value of a node for "got ..." in messages.
std::string describeNode(const toml::node& node) {
  std::ostringstream value;
  node.visit([&](const auto& v) {
    if constexpr (toml::is_value<decltype(v)>) value << v;
  });
  switch (node.type()) {
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::string:
      return "a string (" + tomlQuoted(node.as_string()->get()) + ")";
    case toml::node_type::integer:
      return "an integer (" + value.str() + ")";
    case toml::node_type::floating_point:
      return "a number (" + formatTomlNumber(node.as_floating_point()->get()) + ")";
    case toml::node_type::boolean:
      return "a boolean (" + value.str() + ")";
    default:
      return "a date/time (" + value.str() + ")";
  }
}

/// A scalar node as a StudyValue; fails on `key` for anything else.
StudyValue scalarValue(const std::string& file, const toml::node& node, const std::string& key,
                       const std::string& expected) {
  StudyValue value;
  value.line = lineOf(node);
  if (const auto* integer = node.as_integer()) {
    value.toml = std::to_string(integer->get());
    value.json = value.display = value.toml;
  } else if (const auto* real = node.as_floating_point()) {
    if (!std::isfinite(real->get())) failAt(file, node, key, "expected a finite number");
    value.toml = formatTomlNumber(real->get());
    value.json = value.display = value.toml;
  } else if (const auto* boolean = node.as_boolean()) {
    value.toml = boolean->get() ? "true" : "false";
    value.json = value.display = value.toml;
  } else if (const auto* text = node.as_string()) {
    value.toml = tomlQuoted(text->get());
    value.json = jsonQuote(text->get());
    value.display = text->get();
  } else {
    failAt(file, node, key, "expected " + expected + ", got " + describeNode(node));
  }
  return value;
}

/// A scalar, or an array of scalars (`[0.005, 0.01]`), as a StudyValue; fails on `key` for
/// anything else.
StudyValue studyValue(const std::string& file, const toml::node& node, const std::string& key) {
  constexpr const char* kExpected = "a number, a string, a boolean or an array of them";
  const toml::array* array = node.as_array();
  if (!array) return scalarValue(file, node, key, kExpected);
  StudyValue value;
  value.line = lineOf(node);
  for (std::size_t i = 0; i < array->size(); ++i) {
    const StudyValue element = scalarValue(file, *array->get(i), key, kExpected);
    const char* separator = i == 0 ? "" : ", ";
    value.toml += separator + element.toml;
    value.json += separator + element.json;
    value.display += separator + element.display;
  }
  value.toml = "[" + value.toml + "]";
  value.json = "[" + value.json + "]";
  value.display = "[" + value.display + "]";
  return value;
}

/// A dotted case key usable in `--set KEY=VALUE`: non-empty parts, no '='.
void checkCaseKey(const std::string& file, const Entry& entry, const std::string& table) {
  const std::string& key = entry.key;
  bool ok = !key.empty() && key.find('=') == std::string::npos && key.front() != '.' &&
            key.back() != '.' && key.find("..") == std::string::npos;
  if (!ok) {
    failAt(file, *entry.node, table + "." + key,
           "expected a dotted case key such as \"fluid.h0_m\" (no '=')");
  }
}

std::vector<StudySetting> readSettings(const std::string& file, const toml::table* table) {
  std::vector<StudySetting> settings;
  for (const Entry& entry : entriesInFileOrder(table)) {
    checkCaseKey(file, entry, "set");
    const std::string key = "set." + entry.key;
    settings.push_back({entry.key, studyValue(file, *entry.node, key)});
  }
  return settings;
}

std::vector<StudyAxis> readAxes(const std::string& file, const toml::table* table,
                                const TableReader& root) {
  std::vector<StudyAxis> axes;
  const std::vector<Entry> entries = entriesInFileOrder(table);
  if (entries.empty()) {
    root.fail("grid",
              "missing: a study needs a [grid] with at least one key, e.g. "
              "\"fluid.h0_m\" = [0.004, 0.002]");
  }
  constexpr const char* kExpected = "a non-empty array of values (numbers, strings, booleans)";
  for (const Entry& entry : entries) {
    checkCaseKey(file, entry, "grid");
    const std::string key = "grid." + entry.key;
    const toml::array* array = entry.node->as_array();
    if (!array) {
      failAt(file, *entry.node, key,
             std::string("expected ") + kExpected + ", got " + describeNode(*entry.node));
    }
    if (array->empty()) failAt(file, *entry.node, key, std::string("expected ") + kExpected);
    StudyAxis axis{entry.key, {}, lineOf(*entry.node)};
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      axis.values.push_back(studyValue(file, element, key + "[" + std::to_string(i) + "]"));
      if (axis.values.back().line == 0) axis.values.back().line = axis.line;
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

/// Fails on a key given twice (in the same table through sub-tables, or in [set] and [grid]).
void checkDistinctKeys(const StudySpec& spec) {
  for (std::size_t i = 0; i < spec.axes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.axes[j].key != spec.axes[i].key) continue;
      throw CaseError(
          {spec.file, spec.axes[i].line, "grid." + spec.axes[i].key,
           "given twice in [grid] (also line " + std::to_string(spec.axes[j].line) + ")"});
    }
    for (const StudySetting& setting : spec.settings) {
      if (setting.key != spec.axes[i].key) continue;
      throw CaseError({spec.file, spec.axes[i].line, "grid." + spec.axes[i].key,
                       "also in [set] (line " + std::to_string(setting.value.line) +
                           "): give a key in one of the two"});
    }
  }
  for (std::size_t i = 0; i < spec.settings.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.settings[j].key != spec.settings[i].key) continue;
      throw CaseError({spec.file, spec.settings[i].value.line, "set." + spec.settings[i].key,
                       "given twice in [set]"});
    }
  }
}

/// `path` relative to the directory of `file` (unless absolute), absolute and normalised.
std::string resolveNextTo(const std::string& path, const std::string& file) {
  std::filesystem::path resolved(path);
  if (resolved.is_relative()) resolved = std::filesystem::path(file).parent_path() / resolved;
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(resolved, error);
  return (error ? resolved : absolute).lexically_normal().string();
}

void readStudyTable(TableReader study, StudySpec& spec) {
  if (!study.read("name", spec.name)) {
    study.fail("name", "missing: a study needs a name (it names the output folder)");
  }
  const bool usable = !spec.name.empty() && spec.name != "." && spec.name != ".." &&
                      spec.name.find_first_of("/\\") == std::string::npos;
  study.expect(usable, "name", "a non-empty name without '/' or '\\' (it names the output folder)");
  std::string case_text;
  if (!study.read("case", case_text)) {
    study.fail("case", "missing: the case file of the study (relative to the study file)");
  }
  study.expect(!case_text.empty(), "case", "a case file path");
  spec.case_path = resolveNextTo(case_text, spec.file);
  std::error_code error;
  if (!std::filesystem::is_regular_file(spec.case_path, error)) {
    study.fail("case", "file not found: " + tomlQuoted(spec.case_path) +
                           " (a relative path is relative to the study file's directory)");
  }
  spec.out_dir = (std::filesystem::path("out") / "studies" / spec.name).string();
  if (study.read("out_dir", spec.out_dir)) {
    study.expect(!spec.out_dir.empty(), "out_dir", "a non-empty folder path");
  }
  if (study.read("jobs", spec.jobs)) study.expect(spec.jobs >= 1, "jobs", "an integer >= 1");
  if (study.read("metrics", spec.metrics)) {
    study.expect(!spec.metrics.empty() && !spec.metrics.front().empty(), "metrics",
                 "a non-empty array of strings: a command and its arguments");
  }
  study.finish();
}

std::string paddedIndex(std::size_t index, std::size_t count) {
  std::string text = std::to_string(index);
  const std::size_t width = std::to_string(count > 0 ? count - 1 : 0).size();
  return std::string(width > text.size() ? width - text.size() : 0, '0') + text;
}

void buildVariants(StudySpec& spec) {
  std::size_t count = 1;
  for (const StudyAxis& axis : spec.axes) {
    count *= axis.values.size();
    if (count > kMaxVariants) {
      throw CaseError({spec.file, axis.line, "grid." + axis.key,
                       "the grid has more than " + std::to_string(kMaxVariants) + " variants"});
    }
  }
  for (std::size_t index = 0; index < count; ++index) {
    StudyVariant variant;
    variant.index = index;
    variant.choice.assign(spec.axes.size(), 0);
    std::size_t rest = index;
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      variant.choice[a] = rest % spec.axes[a].values.size();
      rest /= spec.axes[a].values.size();
    }
    for (const StudySetting& setting : spec.settings)
      variant.overrides.push_back(setting.key + "=" + setting.value.toml);
    std::string folder = paddedIndex(index, count);
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const StudyValue& value = spec.axes[a].values[variant.choice[a]];
      variant.overrides.push_back(spec.axes[a].key + "=" + value.toml);
      folder += "_" + spec.axes[a].key + "=" + value.display;
    }
    folder = safeFolderName(folder);
    if (folder.size() > kMaxFolderName) folder.resize(kMaxFolderName);
    variant.folder = folder;
    spec.variants.push_back(std::move(variant));
  }
}

/// True when dotted path `a` is `b` or lies below it.
bool isAtOrBelow(const std::string& a, const std::string& b) {
  return a.starts_with(b) && (a.size() == b.size() || a[b.size()] == '.' || a[b.size()] == '[');
}

/// The variant's grid values as `key=value, ...` for messages.
std::string describeVariant(const StudySpec& spec, const StudyVariant& variant) {
  std::string text = "variant " + std::to_string(variant.index);
  std::string values;
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    values += (values.empty() ? "" : ", ") + spec.axes[a].key + "=" +
              spec.axes[a].values[variant.choice[a]].toml;
  }
  return text + " (" + values + ")";
}

/// A CaseError of loadCase for `variant`, located in the study file when an override caused it.
[[noreturn]] void rethrowForVariant(const CaseError& error, const StudySpec& spec,
                                    const StudyVariant& variant) {
  const std::string where = describeVariant(spec, variant);
  if (error.file() == "--set") {
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const StudyAxis& axis = spec.axes[a];
      if (!isAtOrBelow(error.key(), axis.key) && !isAtOrBelow(axis.key, error.key())) continue;
      throw CaseError({spec.file, axis.values[variant.choice[a]].line, "grid." + axis.key,
                       error.message() + " [" + where + "]"});
    }
    for (const StudySetting& setting : spec.settings) {
      if (!isAtOrBelow(error.key(), setting.key) && !isAtOrBelow(setting.key, error.key())) {
        continue;
      }
      throw CaseError({spec.file, setting.value.line, "set." + setting.key, error.message()});
    }
    throw CaseError({spec.file, 0, "", std::string(error.what()) + " [" + where + "]"});
  }
  throw CaseError(
      {error.file(), error.line(), error.key(),
       error.message() + " [with the overrides of " + where + " of " + spec.file + "]"});
}

}  // namespace

std::string safeFolderName(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '=' || c == '-';
    if (!keep) c = '_';
  }
  return out;
}

StudySpec loadStudy(const std::string& path) {
  std::error_code is_dir_error;
  if (std::filesystem::is_directory(path, is_dir_error)) {
    throw CaseError({path, 0, "",
                     "is a directory, not a study file (give the path of a .toml "
                     "study file, e.g. cases/studies/resolution.toml)"});
  }
  const std::optional<std::string> read = readTextFile(path);
  if (!read) throw CaseError({path, 0, "", "cannot open the study file"});
  const std::string& contents = *read;
  toml::table table;
  try {
    table = toml::parse(std::string_view(contents), std::string_view(path));
  } catch (const toml::parse_error& error) {
    const int line = static_cast<int>(error.source().begin.line);
    throw CaseError({path, line, "", "TOML syntax: " + std::string(error.description())});
  }
  const CaseSources sources{path, {}};
  TableReader root = TableReader::root(table, sources);
  StudySpec spec;
  spec.file = path;
  const TableReader study = root.table("study");
  root.table("set");
  root.table("grid");
  root.finish();
  if (!root.has("study")) root.fail("study", "missing: a study needs a [study] table");
  readStudyTable(study, spec);
  spec.settings = readSettings(path, table["set"].as_table());
  spec.axes = readAxes(path, table["grid"].as_table(), root);
  checkDistinctKeys(spec);
  buildVariants(spec);
  for (StudyVariant& variant : spec.variants) {
    try {
      variant.resolved_case = resolvedCaseToml(loadCase(spec.case_path, variant.overrides));
    } catch (const CaseError& error) {
      rethrowForVariant(error, spec, variant);
    }
  }
  return spec;
}

}  // namespace slamsph::app
