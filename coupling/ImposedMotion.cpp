/// @file ImposedMotion.cpp
/// Piecewise-linear prescribed velocity and its CSV reader (see ImposedMotion.hpp).

#include "coupling/ImposedMotion.hpp"

#include "bodies/CsvText.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace slamsph::coupling {
namespace {

using bodies::parseNumber;
using bodies::splitFields;
using bodies::trim;

/// Velocity of one data row of `n` fields (t first): 2 → vertical, 3 → (vx, vy), 4 → + ω.
ImposedVelocity velocityOfRow(const std::vector<double>& v, const VelocityCsvOptions& options) {
  if (v.size() == 2) {
    const double sign = options.vertical_sign == VerticalVelocitySign::DownPositive ? -1.0 : 1.0;
    return {0.0, sign * v[1], 0.0};
  }
  return {v[1], v[2], v.size() == 4 ? v[3] : 0.0};
}

/// Index i of the segment [t_i, t_{i+1}) holding t, for t_0 ≤ t < t_last.
std::size_t segmentOf(const std::vector<ImposedSample>& s, double t) {
  const auto it = std::upper_bound(
      s.begin(), s.end(), t, [](double value, const ImposedSample& x) { return value < x.t; });
  return static_cast<std::size_t>(it - s.begin()) - 1;
}

}  // namespace

ImposedMotion::ImposedMotion(std::vector<ImposedSample> samples) : samples_(std::move(samples)) {
  cumulative_.resize(samples_.size());
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    // Trapezoid rule: exact for a velocity linear on the segment.
    const double h = samples_[i].t - samples_[i - 1].t;
    const ImposedVelocity& a = samples_[i - 1].velocity;
    const ImposedVelocity& b = samples_[i].velocity;
    cumulative_[i] = {cumulative_[i - 1].dx + 0.5 * h * (a.vx + b.vx),
                      cumulative_[i - 1].dy + 0.5 * h * (a.vy + b.vy),
                      cumulative_[i - 1].dtheta + 0.5 * h * (a.omega + b.omega)};
  }
}

ImposedMotion ImposedMotion::constant(const ImposedVelocity& v) {
  return fromSamples({ImposedSample{0.0, v}});
}

ImposedMotion ImposedMotion::fromSamples(std::vector<ImposedSample> samples) {
  if (samples.empty()) throw std::invalid_argument("imposed motion: no samples");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const ImposedSample& s = samples[i];
    if (!std::isfinite(s.t) || !std::isfinite(s.velocity.vx) || !std::isfinite(s.velocity.vy) ||
        !std::isfinite(s.velocity.omega)) {
      throw std::invalid_argument("imposed motion: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(s.t > samples[i - 1].t)) {
      throw std::invalid_argument("imposed motion: sample times must increase strictly (sample " +
                                  std::to_string(i) + ")");
    }
  }
  return ImposedMotion(std::move(samples));
}

namespace {
/// Fails unless a velocity CSV row (or its header, `what`) has 2 to 4 fields.
template <class Fail>
void checkFieldCount(std::size_t n, const char* what, Fail&& fail) {
  if (n >= 2 && n <= 4) return;
  fail(std::string(what) + " " + std::to_string(n) +
       " fields; expected 2 (t_s, v_ms), 3 (t_s, vx_ms, vy_ms) or 4 (t_s, vx_ms, vy_ms, "
       "omega_rads)");
}

/// The numbers of one data row, each finite; fails naming the column (and its header name).
template <class Fail>
std::vector<double> rowValues(const std::vector<std::string_view>& fields,
                              const std::vector<std::string>& column_names, Fail&& fail) {
  std::vector<double> values(fields.size());
  for (std::size_t c = 0; c < fields.size(); ++c) {
    std::string column = "column " + std::to_string(c + 1);
    if (c < column_names.size()) column += " (" + column_names[c] + ")";
    if (!parseNumber(fields[c], values[c]))
      fail(column + ": '" + std::string(fields[c]) + "' is not a number");
    if (!std::isfinite(values[c]))
      fail(column + ": '" + std::string(fields[c]) + "' is not finite");
  }
  return values;
}
}  // namespace

ImposedMotion ImposedMotion::fromCsv(const std::filesystem::path& path,
                                     const VelocityCsvOptions& options) {
  const std::string name = path.string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(name + ": cannot open the velocity file");

  int line_no = 0, previous_line = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(name + ":" + std::to_string(line_no) + ": " + what);
  };
  std::vector<std::string> column_names;  // from the header, if any
  std::size_t n_fields = 0;               // field count of every row, once known
  std::vector<ImposedSample> samples;
  std::string raw;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = splitFields(line);
    double probe = 0.0;
    const bool first = n_fields == 0;
    if (first && !parseNumber(fields.front(), probe)) {  // header line
      column_names.assign(fields.begin(), fields.end());
      n_fields = fields.size();
      checkFieldCount(n_fields, "header has", fail);
      continue;
    }
    if (first) {
      n_fields = fields.size();
      checkFieldCount(n_fields, "found", fail);
    }
    if (fields.size() != n_fields) {
      fail("found " + std::to_string(fields.size()) + " fields, expected " +
           std::to_string(n_fields));
    }
    const std::vector<double> values = rowValues(fields, column_names, fail);
    if (!samples.empty() && !(values[0] > samples.back().t)) {
      fail("time " + std::string(fields[0]) + " is not greater than the time " +
           std::to_string(samples.back().t) + " of line " + std::to_string(previous_line) +
           " (times must increase strictly)");
    }
    samples.push_back({values[0], velocityOfRow(values, options)});
    previous_line = line_no;
  }
  if (samples.empty()) throw std::runtime_error(name + ": no data rows");
  return ImposedMotion(std::move(samples));
}

ImposedVelocity ImposedMotion::velocityAt(double t) const {
  if (t <= samples_.front().t) return samples_.front().velocity;
  if (t >= samples_.back().t) return samples_.back().velocity;
  const std::size_t i = segmentOf(samples_, t);
  const ImposedSample& a = samples_[i];
  const ImposedSample& b = samples_[i + 1];
  const double s = (t - a.t) / (b.t - a.t);
  const auto lerp = [s](double u, double v) { return u + s * (v - u); };
  return {lerp(a.velocity.vx, b.velocity.vx), lerp(a.velocity.vy, b.velocity.vy),
          lerp(a.velocity.omega, b.velocity.omega)};
}

BodyAcceleration ImposedMotion::accelerationAt(double t) const {
  if (t < samples_.front().t || t >= samples_.back().t) return {};
  const std::size_t i = segmentOf(samples_, t);
  const ImposedSample& a = samples_[i];
  const ImposedSample& b = samples_[i + 1];
  const double h = b.t - a.t;
  return {(b.velocity.vx - a.velocity.vx) / h, (b.velocity.vy - a.velocity.vy) / h,
          (b.velocity.omega - a.velocity.omega) / h};
}

ImposedDisplacement ImposedMotion::integralTo(double t) const {
  const ImposedSample& first = samples_.front();
  if (t <= first.t) {
    const double h = t - first.t;
    return {h * first.velocity.vx, h * first.velocity.vy, h * first.velocity.omega};
  }
  const std::size_t i = t >= samples_.back().t ? samples_.size() - 1 : segmentOf(samples_, t);
  // From sample i to t the velocity is linear (or constant past the end): trapezoid is exact.
  const ImposedVelocity v = velocityAt(t);
  const ImposedVelocity& vi = samples_[i].velocity;
  const double h = t - samples_[i].t;
  return {cumulative_[i].dx + 0.5 * h * (vi.vx + v.vx),
          cumulative_[i].dy + 0.5 * h * (vi.vy + v.vy),
          cumulative_[i].dtheta + 0.5 * h * (vi.omega + v.omega)};
}

ImposedDisplacement ImposedMotion::displacementBetween(double t0, double t1) const {
  const ImposedDisplacement a = integralTo(t0);
  const ImposedDisplacement b = integralTo(t1);
  return {b.dx - a.dx, b.dy - a.dy, b.dtheta - a.dtheta};
}

BodyState ImposedMotion::stateAt(double t, double t0, const BodyState& pose_at_t0) const {
  const ImposedDisplacement d = displacementBetween(t0, t);
  const ImposedVelocity v = velocityAt(t);
  return {{pose_at_t0.x + d.dx, pose_at_t0.y + d.dy, pose_at_t0.theta + d.dtheta},
          {v.vx, v.vy, v.omega}};
}

}  // namespace slamsph::coupling
