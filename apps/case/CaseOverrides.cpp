/// @file CaseOverrides.cpp
#include "apps/case/CaseOverrides.hpp"

#include "bodies/CsvText.hpp"

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "apps/case/CaseError.hpp"

namespace slamsph::app {
namespace {

using bodies::trim;

[[noreturn]] void failOverride(const std::string& key, const std::string& message) {
  throw CaseError({"--set", 0, key, message});
}

/// The dotted key split at '.'; empty parts are an error.
std::vector<std::string> splitKey(const std::string& key, const std::string& override_text) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = key.find('.', begin);
    const std::string part(trim(std::string_view(key).substr(begin, end - begin)));
    if (part.empty()) failOverride(key, "malformed key in '" + override_text + "'");
    parts.push_back(part);
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

/// The override value as a TOML node: a TOML value when `text` is one, otherwise a string.
toml::table parseValue(std::string_view text) {
  try {
    const std::string document = "v = " + std::string(text);
    toml::table parsed = toml::parse(std::string_view(document), std::string_view("--set"));
    if (parsed.size() == 1 && parsed.contains("v")) return parsed;
  } catch (const toml::parse_error&) {
    // Not a TOML value: the text itself is the string value (e.g. tank.shape=half_disc).
  }
  toml::table as_string;
  as_string.insert("v", std::string(text));
  return as_string;
}

/// The name the loader gives element `index` of the array of tables `array` when it has no
/// `name` key (CaseLoader: `body`, `body2`, ...; `P1`, `P2`, ...), or "" for arrays whose
/// elements have no names.
std::string defaultName(const std::string& array, std::size_t index) {
  // Formatted, not `"P" + std::to_string(...)`: GCC 12 warns falsely (-Wrestrict) on that.
  char name[32] = "";
  if (array == "body" && index == 0) return "body";
  if (array == "body") std::snprintf(name, sizeof name, "body%zu", index + 1);
  if (array == "sensor") std::snprintf(name, sizeof name, "P%zu", index + 1);
  return name;
}

/// The index of the element of `array` (the array of tables at dotted path `path`) that
/// `selector` names: by its `name` (or default name), or as `[N]`.
std::size_t selectElement(const toml::array& array, const std::string& path,
                          const std::string& selector, const std::string& key) {
  std::string names;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const toml::table* element = array.get(i)->as_table();
    const std::string name = element->contains("name")
                                 ? element->get("name")->value_or(std::string())
                                 : defaultName(path, i);
    if (!name.empty() && name == selector) return i;
    names += (names.empty() ? "\"" : ", \"") + name + "\"";
  }
  failOverride(key, "no [[" + path + "]] named \"" + selector +
                        "\" (names: " + (names.empty() ? std::string("none") : names) + ")");
}

/// `part` as `NAME[N]`: NAME, and N in `index` (npos when `part` has no index).
std::string splitIndex(const std::string& part, std::size_t& index, const std::string& key) {
  index = std::string::npos;
  const auto open = part.find('[');
  if (open == std::string::npos) return part;
  std::size_t used = 0;
  try {
    if (part.back() != ']') throw std::invalid_argument(part);
    const std::string digits = part.substr(open + 1, part.size() - open - 2);
    index = std::stoul(digits, &used);
    if (used != digits.size() || digits.empty()) throw std::invalid_argument(part);
  } catch (const std::exception&) {
    failOverride(key, "malformed index in '" + part + "' (expected NAME[N])");
  }
  return part.substr(0, open);
}

/// Where an override has reached in the case: a table and its dotted path as the loader names
/// it (`body[1].hull` for `body.wedge.hull`).
struct Place {
  toml::table* table;
  std::string path;
};

/// One step down from `at` by `part`: into a table (created when missing), or into the element
/// of an array of tables that the next part names (consumed: `i` advances).
Place descend(Place at, const std::vector<std::string>& parts, std::size_t& i,
              const std::string& key) {
  std::size_t index = 0;
  const std::string name = splitIndex(parts[i], index, key);
  const std::string path = at.path.empty() ? name : at.path + "." + name;
  toml::node* node = at.table->get(name);
  if (!node && index == std::string::npos) {
    node = at.table->insert(name, toml::table{}).first->second.as_table();
  }
  if (node && node->is_array() && node->as_array()->is_array_of_tables()) {
    toml::array& array = *node->as_array();
    if (index == std::string::npos) {
      if (defaultName(path, 0).empty()) {
        failOverride(key, "the [[" + path + "]] tables have no names: give the index, --set " +
                              path + "[N].KEY=VALUE");
      }
      if (i + 2 >= parts.size()) {
        failOverride(key,
                     "give the element of [[" + path + "]] and a key: " + path + ".NAME.KEY=VALUE");
      }
      index = selectElement(array, path, parts[++i], key);
    }
    if (index >= array.size()) {
      failOverride(key, "[[" + path + "]] has " + std::to_string(array.size()) + " element(s)");
    }
    return {array.get(index)->as_table(), path + "[" + std::to_string(index) + "]"};
  }
  if (!node || index != std::string::npos)
    failOverride(key, "'" + path + "' is not an array of tables");
  if (!node->is_table()) failOverride(key, "'" + path + "' is not a table");
  return {node->as_table(), path};
}

/// The table that holds the last part of `parts` (tables created where missing), and the
/// dotted key of the override as the loader names it.
Place parentTable(toml::table& root, const std::vector<std::string>& parts,
                  const std::string& key) {
  Place at{&root, ""};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i)
    at = descend(at, parts, i, key);
  return at;
}

/// Applies one `key=value` override; returns the dotted key.
std::string applyOverride(toml::table& root, const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) failOverride(text, "expected KEY=VALUE, got '" + text + "'");
  const std::string key(trim(std::string_view(text).substr(0, equals)));
  const std::vector<std::string> parts = splitKey(key, text);
  toml::table value = parseValue(trim(std::string_view(text).substr(equals + 1)));
  const Place parent = parentTable(root, parts, key);
  value.get("v")->visit(
      [&](auto& node) { parent.table->insert_or_assign(parts.back(), std::move(node)); });
  return parent.path.empty() ? parts.back() : parent.path + "." + parts.back();
}

}  // namespace

std::vector<std::string> applyOverrides(toml::table& root,
                                        const std::vector<std::string>& overrides) {
  std::vector<std::string> keys;
  keys.reserve(overrides.size());
  for (const auto& text : overrides)
    keys.push_back(applyOverride(root, text));
  return keys;
}

}  // namespace slamsph::app
