/// @file TableReader.cpp
#include "apps/case/TableReader.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>
#include <utility>

#include "apps/case/CaseWriter.hpp"

namespace slamsph::app {
namespace {

/// The pseudo file name of values given on the command line.
constexpr std::string_view kOverrideFile = "--set";

/// True when `path` is `prefix` or lies below it (`prefix.` or `prefix[`).
bool isAtOrBelow(std::string_view path, std::string_view prefix) {
  if (!path.starts_with(prefix)) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

/// `[path]` without array indices (`body[0].hull` -> `[body.hull]`): a table's name in messages.
std::string tableTitle(std::string_view path) {
  std::string text = "[";
  bool in_index = false;
  for (const char c : path) {
    if (c == '[') in_index = true;
    if (!in_index) text += c;
    if (c == ']') in_index = false;
  }
  text += ']';
  return text;
}

/// Levenshtein distance, for "did you mean" hints.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

/// True when `unknown` looks like a misspelling of `known` (close, or one a prefix of the other).
bool isLikelyTypo(std::string_view unknown, std::string_view known) {
  const bool prefix =
      unknown.size() >= 2 && (known.starts_with(unknown) || unknown.starts_with(known));
  return prefix || editDistance(unknown, known) <= 2;
}

/// The value of a node as TOML text (arrays element by element), or "a table".
std::string describe(const toml::node& node) {
  if (node.is_table()) return "a table";
  if (const auto* array = node.as_array()) {
    if (array->is_array_of_tables()) return "an array of tables";
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i)
      text += (i == 0 ? "" : ", ") + describe(*array->get(i));
    return text + "]";
  }
  if (const auto* text = node.as_string()) return "\"" + text->get() + "\"";
  if (const auto* real = node.as_floating_point()) return formatTomlNumber(real->get());
  std::ostringstream text;
  node.visit([&](const auto& value) { text << value; });
  return text.str();
}

/// "a string (\"abc\")", "an integer (3)", ...: the type of a node and its value.
std::string describeTyped(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string (" + describe(node) + ")";
    case toml::node_type::integer:
      return "an integer (" + describe(node) + ")";
    case toml::node_type::floating_point:
      return "a number (" + describe(node) + ")";
    case toml::node_type::boolean:
      return "a boolean (" + describe(node) + ")";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time (" + describe(node) + ")";
    case toml::node_type::array:
      return node.as_array()->is_array_of_tables() ? describe(node)
                                                   : "an array (" + describe(node) + ")";
    default:
      return describe(node);
  }
}

}  // namespace

bool CaseSources::isOverridden(std::string_view path) const {
  return std::any_of(overridden.begin(), overridden.end(),
                     [&](const std::string& key) { return isAtOrBelow(path, key); });
}

bool CaseSources::hasOverrideBelow(std::string_view path) const {
  return std::any_of(overridden.begin(), overridden.end(),
                     [&](const std::string& key) { return isAtOrBelow(key, path); });
}

TableReader::TableReader(const toml::table* table, std::string path, std::string title,
                         const CaseSources& sources)
    : table_(table), path_(std::move(path)), title_(std::move(title)), sources_(&sources) {}

TableReader TableReader::root(const toml::table& root, const CaseSources& sources) {
  return TableReader(&root, "", "top-level", sources);
}

const toml::node* TableReader::lookUp(std::string_view key) {
  if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
    allowed_.emplace_back(key);
  }
  return table_ ? table_->get(key) : nullptr;
}

bool TableReader::read(std::string_view key, double& out) {
  const toml::node* node = lookUp(key);
  if (!node) return false;
  if (const auto* real = node->as_floating_point()) {
    out = real->get();
  } else if (const auto* integer = node->as_integer()) {
    out = static_cast<double>(integer->get());
  } else {
    failType(key, "a number");
  }
  expect(std::isfinite(out), key, "a finite number");
  return true;
}

bool TableReader::read(std::string_view key, long& out) {
  const toml::node* node = lookUp(key);
  if (!node) return false;
  const auto* integer = node->as_integer();
  if (!integer) failType(key, "an integer");
  out = static_cast<long>(integer->get());
  return true;
}

bool TableReader::read(std::string_view key, int& out) {
  long wide = 0;
  if (!read(key, wide)) return false;
  expect(wide >= INT_MIN && wide <= INT_MAX, key, "an integer within the 32-bit range");
  out = static_cast<int>(wide);
  return true;
}

bool TableReader::read(std::string_view key, bool& out) {
  const toml::node* node = lookUp(key);
  if (!node) return false;
  const auto* boolean = node->as_boolean();
  if (!boolean) failType(key, "a boolean (true or false)");
  out = boolean->get();
  return true;
}

bool TableReader::read(std::string_view key, std::string& out) {
  const toml::node* node = lookUp(key);
  if (!node) return false;
  const auto* text = node->as_string();
  if (!text) failType(key, "a string");
  out = text->get();
  return true;
}

const toml::array& TableReader::arrayAt(std::string_view key, const toml::node& node,
                                        std::string_view expected) const {
  const toml::array* array = node.as_array();
  if (!array) failType(key, expected);
  return *array;
}

bool TableReader::read(std::string_view key, std::vector<double>& out) {
  const toml::node* node = lookUp(key);
  if (!node) return false;
  constexpr std::string_view kExpected = "an array of numbers";
  const toml::array& array = arrayAt(key, *node, kExpected);
  std::vector<double> values;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const toml::node& element = *array.get(i);
    const std::string where = ", element " + std::to_string(i) + " is ";
    if (const auto* real = element.as_floating_point()) {
      values.push_back(real->get());
    } else if (const auto* integer = element.as_integer()) {
      values.push_back(static_cast<double>(integer->get()));
    } else {
      fail(key, "expected " + std::string(kExpected) + where + describeTyped(element));
    }
    if (!std::isfinite(values.back())) {
      fail(key, "expected an array of finite numbers" + where + describe(element));
    }
  }
  out = std::move(values);
  return true;
}

bool TableReader::read(std::string_view key, std::vector<std::string>& out) {
  const toml::node* node = lookUp(key);
  if (!node) return false;
  constexpr std::string_view kExpected = "an array of strings";
  const toml::array& array = arrayAt(key, *node, kExpected);
  std::vector<std::string> values;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const toml::node& element = *array.get(i);
    const auto* text = element.as_string();
    if (!text) {
      fail(key, "expected " + std::string(kExpected) + ", element " + std::to_string(i) + " is " +
                    describeTyped(element));
    }
    values.push_back(text->get());
  }
  out = std::move(values);
  return true;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node* node = lookUp(key);
  const std::string path = keyPath(key);
  const std::string title = tableTitle(path);
  if (node && !node->is_table()) failType(key, "a table (" + title + ")");
  return TableReader(node ? node->as_table() : nullptr, path, title, *sources_);
}

std::vector<TableReader> TableReader::tableArray(std::string_view key) {
  const toml::node* node = lookUp(key);
  const std::string path = keyPath(key);
  // `--set` reaches an element of an array of tables by its index (`body[1].x_m`, which the
  // overrides make of `body.NAME.x_m`), never the array as a whole.
  const bool whole = std::any_of(
      sources_->overridden.begin(), sources_->overridden.end(), [&](const std::string& set) {
        return set == path || (set.starts_with(path) && set[path.size()] == '.');
      });
  if (whole) {
    throw CaseError({std::string(kOverrideFile), 0, path,
                     "arrays of tables ([[" + path +
                         "]]) can't be set with --set as a whole; set a key of "
                         "one element: --set " +
                         path + "[N].KEY=VALUE, or " + path +
                         ".NAME.KEY=VALUE for a named [[body]] or [[sensor]]"});
  }
  std::vector<TableReader> readers;
  if (!node) return readers;
  const toml::array* array = node->as_array();
  if (!array || !array->is_array_of_tables())
    failType(key, "an array of tables ([[" + path + "]])");
  for (std::size_t i = 0; i < array->size(); ++i) {
    readers.push_back(TableReader(array->get(i)->as_table(), path + "[" + std::to_string(i) + "]",
                                  "[[" + path + "]]", *sources_));
  }
  return readers;
}

bool TableReader::has(std::string_view key) const {
  return table_ && table_->contains(key);
}

std::string TableReader::keyPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

CaseErrorInfo TableReader::locate(std::string_view key) const {
  const std::string path = keyPath(key);
  if (sources_->isOverridden(path)) return {std::string(kOverrideFile), 0, path, ""};
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  if (node && node->source().begin.line > 0) {
    return {sources_->file, static_cast<int>(node->source().begin.line), path, ""};
  }
  if (!path_.empty() && table_ && table_->source().begin.line > 0) {
    return {sources_->file, static_cast<int>(table_->source().begin.line), path, ""};
  }
  if (!path_.empty() && sources_->hasOverrideBelow(path_)) {
    return {std::string(kOverrideFile), 0, path, ""};
  }
  return {sources_->file, 0, path, ""};
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  CaseErrorInfo info = locate(key);
  info.message = message;
  throw CaseError(std::move(info));
}

void TableReader::failType(std::string_view key, std::string_view expected) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  fail(key,
       "expected " + std::string(expected) + ", got " + (node ? describeTyped(*node) : "nothing"));
}

void TableReader::expect(bool ok, std::string_view key, std::string_view expectation) const {
  if (ok) return;
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  fail(key, "expected " + std::string(expectation) + (node ? ", got " + describe(*node) : ""));
}

std::string TableReader::allowedKeysText() const {
  std::string text;
  for (const auto& key : allowed_)
    text += (text.empty() ? "" : ", ") + key;
  return text;
}

void TableReader::finish() const {
  if (!table_) return;
  std::string unknown;
  long best_rank = LONG_MAX;
  for (const auto& [key, node] : *table_) {
    if (std::find(allowed_.begin(), allowed_.end(), key.str()) != allowed_.end()) continue;
    const int line = locate(key.str()).line;
    const long rank = line > 0 ? line : LONG_MAX - 1;  // file order first, then --set keys
    if (rank < best_rank) best_rank = rank, unknown = key.str();
  }
  if (unknown.empty()) return;
  std::string message = "unknown key (allowed " + title_ + " keys: " + allowedKeysText() + ")";
  for (const auto& key : allowed_) {
    if (isLikelyTypo(unknown, key)) {
      message += "; did you mean '" + key + "'?";
      break;
    }
  }
  fail(unknown, message);
}

}  // namespace slamsph::app
