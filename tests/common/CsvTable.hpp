#pragma once
/// @file CsvTable.hpp
/// Reading the numeric CSV outputs (bodies.csv, sensors.csv, energy.csv) into named columns.

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace slamsph::test {

/// Columns of a CSV by header name.
using Table = std::map<std::string, std::vector<double>>;

/// Reads a CSV with a header line into columns; "nan"/"inf" fields are read as such; lines that
/// start with '#' (the source headers of reference files) are skipped.
inline Table readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
  }
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');)
    names.push_back(c);
  Table t;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ls(line);
    std::string c;
    for (std::size_t k = 0; std::getline(ls, c, ',') && k < names.size(); ++k)
      t[names[k]].push_back(std::stod(c));
  }
  return t;
}

}  // namespace slamsph::test
