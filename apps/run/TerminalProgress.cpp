/// @file TerminalProgress.cpp
/// Throttled progress lines.
#include "apps/run/TerminalProgress.hpp"

#include <unistd.h>

#include <cmath>
#include <limits>

namespace slamsph::app {

ProgressReporter::ProgressReporter(const ProgressOptions& options) : options_(options) {
  switch (options_.style) {
    case ProgressStyle::Terminal:
      terminal_ = true;
      break;
    case ProgressStyle::Plain:
      terminal_ = false;
      break;
    case ProgressStyle::Auto:
      terminal_ = options_.stream != nullptr && ::isatty(::fileno(options_.stream)) == 1;
      break;
  }
}

void ProgressReporter::update(const ProgressInfo& info) {
  if (options_.quiet || options_.stream == nullptr) return;
  if (!have_origin_) {
    have_origin_ = true;
    origin_t_s_ = info.t_s;
    origin_wall_s_ = info.wall_s;
  }
  if (printed_any_ && info.wall_s < next_print_wall_s_) return;
  print(info, false);
  printed_any_ = true;
  next_print_wall_s_ =
      info.wall_s + (terminal_ ? options_.terminal_interval_s : options_.interval_s);
}

void ProgressReporter::finish(const ProgressInfo& info) {
  if (options_.quiet || options_.stream == nullptr) return;
  print(info, true);
}

void ProgressReporter::breakLine() {
  if (!line_pending_) return;
  std::fputc('\n', options_.stream);
  std::fflush(options_.stream);
  line_pending_ = false;
  last_width_ = 0;
}

double ProgressReporter::etaSeconds(const ProgressInfo& info) const {
  if (info.t_s >= info.end_s) return 0.0;
  const double simulated = info.t_s - origin_t_s_;
  const double wall = info.wall_s - origin_wall_s_;
  if (!have_origin_ || simulated <= 0.0 || wall <= 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Average rate since the first update: the time step changes during an impact, so any
  // estimate is rough; the average is the steadiest.
  return (info.end_s - info.t_s) * wall / simulated;
}

void ProgressReporter::print(const ProgressInfo& info, bool final_line) {
  const std::string text =
      (final_line ? "done: " : "") + formatProgressLine(info, final_line ? 0.0 : etaSeconds(info));
  std::FILE* out = options_.stream;
  if (terminal_) {
    // Pad with blanks over the rest of a longer previous line.
    const std::size_t pad = last_width_ > text.size() ? last_width_ - text.size() : 0;
    std::fprintf(out, "\r%s%*s", text.c_str(), static_cast<int>(pad), "");
    last_width_ = text.size();
    line_pending_ = true;
    if (final_line) breakLine();
  } else {
    std::fprintf(out, "%s\n", text.c_str());
  }
  std::fflush(out);
}

std::string formatRate(double per_s) {
  if (!std::isfinite(per_s) || per_s < 0.0) return "-";
  if (per_s == 0.0) return "0";
  int exponent = static_cast<int>(std::floor(std::log10(per_s)));
  double mantissa = per_s / std::pow(10.0, exponent);
  if (std::round(mantissa * 100.0) >= 1000.0) {  // 9.996 rounds to 10.00: carry into exponent
    mantissa /= 10.0;
    ++exponent;
  } else if (mantissa < 1.0) {  // log10 rounding just below a power of ten
    mantissa *= 10.0;
    --exponent;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2fe%d", mantissa, exponent);
  return buf;
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  const long long total = static_cast<long long>(std::floor(seconds));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, (total / 60) % 60, total % 60);
  return buf;
}

std::string formatProgressLine(const ProgressInfo& info, double eta_s) {
  const double percent = info.end_s > 0.0 ? 100.0 * info.t_s / info.end_s : 0.0;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "t %.6g/%.6g s (%.1f%%) | step %ld | %zu particles | wall %s | ETA %s | %s "
                "particle-steps/s",
                info.t_s, info.end_s, percent, info.step, info.particles,
                formatDuration(info.wall_s).c_str(), formatDuration(eta_s).c_str(),
                formatRate(info.particle_steps_per_s).c_str());
  return buf;
}

}  // namespace slamsph::app
