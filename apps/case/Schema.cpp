#include "apps/case/Schema.hpp"

namespace slamsph::app {

namespace {
std::string num(double v) {
  // Bounds as a reader writes them: 1 rather than 1.0, 0.5 as it is.
  std::string s = formatTomlNumber(v);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}
}  // namespace

bool Range::holds(double v) const {
  switch (kind) {
    case Kind::Any:
      return true;
    case Kind::Positive:
      return v > 0.0;
    case Kind::NonNegative:
      return v >= 0.0;
    case Kind::Above:
      return v > lo;
    case Kind::AtLeast:
      return v >= lo;
    case Kind::Closed:
      return v >= lo && v <= hi;
    case Kind::OpenClosed:
      return v > lo && v <= hi;
    case Kind::Open:
      return v > lo && v < hi;
  }
  return false;
}

std::string Range::expectation(bool integer) const {
  std::string what = integer ? "an integer" : "a number";
  switch (kind) {
    case Kind::Any:
      return what;
    case Kind::Positive:
      return what + " > 0";
    case Kind::NonNegative:
      return what + " >= 0";
    case Kind::Above:
      return what + " > " + num(lo);
    case Kind::AtLeast:
      return what + " >= " + num(lo);
    default:
      return what + " in " + text();
  }
}

std::string Range::text() const {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
  auto join = [](std::string_view a, double x, std::string_view b, double y, std::string_view c) {
    std::string out(a);
    out += num(x);
    out += b;
    if (!c.empty()) {
      out += num(y);
      out += c;
    }
    return out;
  };
  switch (kind) {
    case Kind::Any:
      return "–";
    case Kind::Positive:
      return "> 0";
    case Kind::NonNegative:
      return "≥ 0";
    case Kind::Above:
      return join("> ", lo, "", 0.0, "");
    case Kind::AtLeast:
      return join("≥ ", lo, "", 0.0, "");
    case Kind::Closed:
      return join("[", lo, ", ", hi, "]");
    case Kind::OpenClosed:
      return join("(", lo, ", ", hi, "]");
    case Kind::Open:
      return join("(", lo, ", ", hi, ")");
  }
  return "";
}

}  // namespace slamsph::app
