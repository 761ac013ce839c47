#pragma once
/// @file FlatJson.hpp
/// A small reader of nested JSON documents (run.json, metrics.json) that flattens them into
/// dotted keys, for the study table (`slamsph study`, docs/study-format.md).

#include <map>
#include <string>

namespace slamsph::app {

/// The leaves of a JSON document under their dotted paths: `{"a": {"b": 1.5}, "c": [2, "x"]}`
/// gives numbers `a.b` = 1.5 and `c.0` = 2, and strings `c.1` = "x". Booleans and null are
/// left out.
struct FlatJson {
  std::map<std::string, double> numbers;       ///< numeric leaves, by dotted path
  std::map<std::string, std::string> strings;  ///< string leaves (decoded), by dotted path
};

/// Parses the JSON text `text` (any value at the top; a scalar top level has the path "").
/// Throws std::runtime_error naming `source` and the byte offset on malformed JSON.
FlatJson flattenJson(const std::string& text, const std::string& source);

/// Reads and flattens the JSON file `path`. Throws std::runtime_error naming the path when it
/// cannot be read or parsed.
FlatJson readFlatJson(const std::string& path);

}  // namespace slamsph::app
