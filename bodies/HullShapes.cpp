/// @file HullShapes.cpp
/// Wedge and cylinder builders and the CSV polygon reader.

#include "bodies/HullShapes.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "bodies/CsvText.hpp"
#include "bodies/MassProperties.hpp"

namespace slamsph::bodies {

namespace {

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("wedge: ") + what + " is not finite");
  }
}

void requireDeadrise(double beta_rad, const char* what) {
  requireFinite(beta_rad, what);
  if (beta_rad < 0.0 || beta_rad >= std::numbers::pi / 2.0) {
    throw std::invalid_argument(std::string("wedge: ") + what + " must be in [0, pi/2), got " +
                                std::to_string(beta_rad));
  }
}

/// "PATH:LINE: WHAT (lines L1 and L2)" for the vertices at fault of `error` (read from the lines
/// `vertex_lines` of the file `path`); "PATH: WHAT" when the polygon as a whole is at fault.
std::string polygonErrorText(const std::string& path, const std::vector<std::size_t>& vertex_lines,
                             const HullPolygonError& error) {
  std::vector<std::size_t> lines;
  for (const std::size_t vertex : error.vertices()) {
    if (vertex < vertex_lines.size()) lines.push_back(vertex_lines[vertex]);
  }
  if (lines.empty()) return path + ": " + error.what();
  std::string text = path + ":" + std::to_string(lines.front()) + ": " + error.what();
  if (lines.size() == 1) return text;
  text += " (lines ";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (k > 0) text += k + 1 == lines.size() ? " and " : ", ";
    text += std::to_string(lines[k]);
  }
  return text + ")";
}

}  // namespace

WedgeParams zhaoWedgeParams(double side_height_m) {
  WedgeParams p;
  p.deadrise_rad = std::numbers::pi / 6.0;
  p.half_breadth_m = 0.25;
  p.side_height_m = side_height_m;
  return p;
}

HullPolygon makeWedge(const WedgeParams& params) {
  const double beta_s = params.deadrise_rad;
  const double beta_p = params.port_deadrise_rad.value_or(params.deadrise_rad);
  requireDeadrise(beta_s, "starboard deadrise");
  requireDeadrise(beta_p, "port deadrise");
  const double b = params.half_breadth_m;
  requireFinite(b, "half breadth");
  if (!(b > 0.0)) throw std::invalid_argument("wedge: half breadth must be positive");
  requireFinite(params.side_height_m, "side height");
  if (params.side_height_m < 0.0) {
    throw std::invalid_argument("wedge: side height must be non-negative");
  }
  requireFinite(params.heel_rad, "heel");
  requireFinite(params.given_origin_m.x, "given origin x");
  requireFinite(params.given_origin_m.y, "given origin y");

  const double y_knuckle_s = b * std::tan(beta_s);
  const double y_knuckle_p = b * std::tan(beta_p);
  const double y_top = std::max(y_knuckle_s, y_knuckle_p) + params.side_height_m;
  std::vector<Vec2> v;
  v.push_back({0.0, 0.0});  // keel
  v.push_back({b, y_knuckle_s});
  if (y_top > y_knuckle_s) v.push_back({b, y_top});
  if (y_top > y_knuckle_p) v.push_back({-b, y_top});
  v.push_back({-b, y_knuckle_p});
  for (Vec2& p : v)
    p = rotated(p, params.heel_rad);  // heel about the keel

  HullPolygon hull(std::move(v));
  switch (params.origin) {
    case WedgeOrigin::Keel:
      return hull;
    case WedgeOrigin::Centroid:
      return recentredAtCentroid(hull);
    case WedgeOrigin::Given:
      return hull.translated(-rotated(params.given_origin_m, params.heel_rad));
  }
  return hull;
}

HullPolygon makeCylinder(double radius_m, std::size_t n_segments) {
  if (!std::isfinite(radius_m) || !(radius_m > 0.0)) {
    throw std::invalid_argument("cylinder: radius must be finite and positive");
  }
  if (n_segments < 3) throw std::invalid_argument("cylinder: needs at least 3 segments");
  std::vector<Vec2> v(n_segments);
  for (std::size_t k = 0; k < n_segments; ++k) {
    const double theta = -std::numbers::pi / 2.0 + 2.0 * std::numbers::pi * static_cast<double>(k) /
                                                       static_cast<double>(n_segments);
    v[k] = {radius_m * std::cos(theta), radius_m * std::sin(theta)};
  }
  return HullPolygon(std::move(v));
}

HullPolygon readPolygonCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open hull polygon file '" + path + "'");
  std::vector<Vec2> vertices;
  std::vector<std::size_t> vertex_lines;  // line of each vertex in the file
  std::string line;
  std::size_t line_no = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view row = trim(line);
    if (row.empty() || row.front() == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    const auto comma = row.find(',');
    if (comma == std::string_view::npos || row.find(',', comma + 1) != std::string_view::npos) {
      throw std::runtime_error(where + "expected two comma-separated fields x_m,y_m, got '" +
                               std::string(row) + "'");
    }
    double x = 0.0;
    double y = 0.0;
    const bool x_ok = parseNumber(row.substr(0, comma), x);
    const bool y_ok = parseNumber(row.substr(comma + 1), y);
    if (header_allowed && !x_ok && !y_ok) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (!x_ok || !y_ok || !std::isfinite(x) || !std::isfinite(y)) {
      throw std::runtime_error(where + "expected two finite numbers x_m,y_m, got '" +
                               std::string(row) + "'");
    }
    vertices.push_back({x, y});
    vertex_lines.push_back(line_no);
  }
  if (in.bad()) throw std::runtime_error("error reading hull polygon file '" + path + "'");
  if (vertices.size() > 1 && vertices.back() == vertices.front()) {
    vertices.pop_back();
    vertex_lines.pop_back();
  }
  try {
    return HullPolygon(std::move(vertices));
  } catch (const HullPolygonError& e) {
    throw std::runtime_error(polygonErrorText(path, vertex_lines, e));
  }
}

}  // namespace slamsph::bodies
