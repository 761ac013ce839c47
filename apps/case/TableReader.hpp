#pragma once
/// @file TableReader.hpp
/// Typed, validated access to one TOML table of a case file, with error locations.
///
/// A reader remembers every key it was asked for; finish() then reports any other key of the
/// table as unknown, listing the allowed ones. New case tables (e.g. `[[body]]`) are read by
/// asking a reader for their keys and calling finish() on it.

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "apps/case/CaseError.hpp"

namespace slamsph::app {

/// Where the values of a case came from: the file, and the dotted keys replaced by `--set`.
struct CaseSources {
  std::string file;                     ///< case file path (or a name for in-memory text)
  std::vector<std::string> overridden;  ///< dotted keys given with `--set`, in order

  /// True when `path` was given with `--set` or lies inside a value given with `--set`.
  bool isOverridden(std::string_view path) const;
  /// True when some `--set` key is `path` or lies below it (e.g. `fluid.block.x_min_m`).
  bool hasOverrideBelow(std::string_view path) const;
};

/// Reads the keys of one table; every read() returns false (leaving `out`) when the key is absent.
class TableReader {
 public:
  /// Reader of the top-level table of a case; `root` and `sources` must outlive it.
  static TableReader root(const toml::table& root, const CaseSources& sources);

  /// Reads a number; integers are accepted; infinities and NaN are rejected.
  bool read(std::string_view key, double& out);
  /// Reads an integer that fits an int.
  bool read(std::string_view key, int& out);
  /// Reads an integer.
  bool read(std::string_view key, long& out);
  /// Reads a boolean.
  bool read(std::string_view key, bool& out);
  /// Reads a string.
  bool read(std::string_view key, std::string& out);
  /// Reads an array of numbers (integers accepted; infinities and NaN rejected); may be empty.
  bool read(std::string_view key, std::vector<double>& out);
  /// Reads an array of strings; may be empty.
  bool read(std::string_view key, std::vector<std::string>& out);

  /// Reads a string naming an enum value; `parse` maps a name to it, `names` lists the valid ones.
  template <class Enum, class Parse>
  bool readEnum(std::string_view key, Enum& out, Parse parse,
                const std::vector<std::string>& names);

  /// Reader of the sub-table `key`; an absent table gives a reader with no keys.
  TableReader table(std::string_view key);
  /// Readers of the array of tables `key` (`[[key]]`); absent gives none. Not settable by `--set`.
  std::vector<TableReader> tableArray(std::string_view key);

  /// True when the table has `key` (does not count as a read).
  bool has(std::string_view key) const;
  /// Dotted path of `key` in this table, e.g. `fluid.h0_m` or `fluid.block[0].x_min_m`.
  std::string keyPath(std::string_view key) const;

  /// Throws a CaseError about `key`, located at its value (or, when absent, at this table).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  /// When `ok` is false, fails with "expected EXPECTATION, got VALUE".
  void expect(bool ok, std::string_view key, std::string_view expectation) const;
  /// Fails on the first key (in file order) that no read asked for, listing the allowed keys.
  void finish() const;

 private:
  TableReader(const toml::table* table, std::string path, std::string title,
              const CaseSources& sources);

  const toml::node* lookUp(std::string_view key);
  const toml::array& arrayAt(std::string_view key, const toml::node& node,
                             std::string_view expected) const;
  [[noreturn]] void failType(std::string_view key, std::string_view expected) const;
  CaseErrorInfo locate(std::string_view key) const;
  std::string allowedKeysText() const;

  const toml::table* table_;          // null: the table is absent
  std::string path_;                  // dotted path ("" for the top level)
  std::string title_;                 // how the table is named in messages
  const CaseSources* sources_;        // never null
  std::vector<std::string> allowed_;  // keys asked for, in order
};

template <class Enum, class Parse>
bool TableReader::readEnum(std::string_view key, Enum& out, Parse parse,
                           const std::vector<std::string>& names) {
  std::string text;
  if (!read(key, text)) return false;
  const auto value = parse(text);
  if (!value) {
    std::string list;
    for (const auto& name : names)
      list += (list.empty() ? "\"" : ", \"") + name + "\"";
    fail(key, "expected one of " + list + ", got \"" + text + "\"");
  }
  out = *value;
  return true;
}

}  // namespace slamsph::app
