/// @file RunReport.cpp
/// Hand-written JSON for run.json (read back by apps/io/FlatJson, the one JSON reader).
#include "apps/io/RunReport.hpp"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <vector>

#include "apps/io/AtomicFile.hpp"
#include "apps/io/Version.hpp"

namespace slamsph::app {
namespace {

/// Length of the valid UTF-8 sequence starting at s[i], or 0 when it is not valid
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8SequenceLength(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  std::size_t len = 0;
  unsigned min = 0;
  unsigned cp = 0;
  if (b0 < 0x80) return 1;
  if ((b0 & 0xE0) == 0xC0) {
    len = 2, min = 0x80, cp = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    len = 3, min = 0x800, cp = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    len = 4, min = 0x10000, cp = b0 & 0x07;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return len;
}

std::string jsonInt(std::int64_t value) {
  return std::to_string(value);
}

}  // namespace

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::Running:
      return "running";
    case RunStatus::Completed:
      return "completed";
    case RunStatus::Failed:
      return "failed";
    case RunStatus::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string jsonQuote(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t len = utf8SequenceLength(text, i);
    if (len == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER for a byte that is not UTF-8
      ++i;
      continue;
    }
    if (len > 1) {
      out.append(text, i, len);
      i += len;
      continue;
    }
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
  return out;
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

void writeRunJson(const std::string& path, const RunFigures& f) {
  std::vector<std::pair<std::string, std::string>> fields = {
      {"status", jsonQuote(toString(f.status))},
      {"message", jsonQuote(f.message)},
      {"version", jsonQuote(f.version)},
      {"case_name", jsonQuote(f.case_name)},
      {"particles", jsonInt(f.particles)},
      {"particles_now", jsonInt(f.particles_now)},
      {"particles_removed", jsonInt(f.particles_removed)},
      {"ghosts", jsonInt(f.ghosts)},
      {"steps", jsonInt(f.steps)},
      {"simulated_time_s", jsonNumber(f.simulated_time_s)},
      {"end_time_s", jsonNumber(f.end_time_s)},
      {"skipped_time_s", jsonNumber(f.skipped_time_s)},
      {"wall_s", jsonNumber(f.wall_s)},
      {"particle_steps_per_s", jsonNumber(f.particle_steps_per_s)},
      {"pair_interactions_per_s", jsonNumber(f.pair_interactions_per_s)},
      {"threads", jsonInt(f.threads)},
      {"peak_memory_bytes", jsonInt(f.peak_memory_bytes)},
      {"neighbour_rebuilds", jsonInt(f.neighbour_rebuilds)},
  };
  std::set<std::string> keys;
  for (const auto& field : fields)
    keys.insert(field.first);
  const auto addExtra = [&](const std::string& key, std::string value) {
    if (!keys.insert(key).second) {
      throw std::invalid_argument("writeRunJson: key \"" + key + "\" given twice");
    }
    fields.emplace_back(key, std::move(value));
  };
  for (const auto& [key, value] : f.extra_numbers)
    addExtra(key, jsonNumber(value));
  for (const auto& [key, value] : f.extra_strings)
    addExtra(key, jsonQuote(value));

  std::string out = "{\n";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    out += "  " + jsonQuote(fields[i].first) + ": " + fields[i].second;
    out += i + 1 < fields.size() ? ",\n" : "\n";
  }
  out += "}\n";
  writeFileAtomically(path, out);
}

RunReport::RunReport(std::string path) : path_(std::move(path)) {
  figures_.version = versionString();
}

std::int64_t peakMemoryBytes() {
  struct rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::int64_t>(usage.ru_maxrss) * 1024;  // ru_maxrss is in KiB on Linux
}

}  // namespace slamsph::app
