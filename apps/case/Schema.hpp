#pragma once
/// @file Schema.hpp
/// One schema per config section: a table of keys, each {key, member, unit, range, default,
/// doc}, that drives reading (with the range check), writing the resolved case, and the key
/// tables of docs/case-format.md. A new key is one row of its section's table (CaseSchema.cpp).

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "apps/case/CaseWriter.hpp"
#include "apps/case/TableReader.hpp"

namespace slamsph::app {

/// The values a numeric key accepts.
struct Range {
  /// How the bounds apply.
  enum class Kind {
    Any,          ///< every finite number
    Positive,     ///< > 0
    NonNegative,  ///< ≥ 0
    Above,        ///< > lo
    Closed,       ///< [lo, hi]
    OpenClosed,   ///< (lo, hi]
    Open,         ///< (lo, hi)
    AtLeast       ///< ≥ lo
  };
  Kind kind = Kind::Any;  ///< which bounds
  double lo = 0.0;        ///< lower bound
  double hi = 0.0;        ///< upper bound

  /// True when `v` lies in the range.
  bool holds(double v) const;
  /// The expectation of an error message ("a number in [1, 3]", "an integer >= 1").
  std::string expectation(bool integer) const;
  /// The docs' "allowed" column ("> 0", "[1, 3]", "–").
  std::string text() const;
};

/// Range shorthands.
inline Range any() {
  return {};
}
/// > 0
inline Range positive() {
  return {Range::Kind::Positive};
}
/// ≥ 0
inline Range nonNegative() {
  return {Range::Kind::NonNegative};
}
/// > lo
inline Range greaterThan(double lo) {
  return {Range::Kind::Above, lo};
}
/// ≥ lo
inline Range atLeast(double lo) {
  return {Range::Kind::AtLeast, lo};
}
/// [lo, hi]
inline Range closed(double lo, double hi) {
  return {Range::Kind::Closed, lo, hi};
}
/// (lo, hi]
inline Range openClosed(double lo, double hi) {
  return {Range::Kind::OpenClosed, lo, hi};
}
/// (lo, hi)
inline Range open(double lo, double hi) {
  return {Range::Kind::Open, lo, hi};
}

/// One key of the section struct S.
template <class S>
struct Key {
  std::string name;            ///< the key as written in the case file
  std::string type;            ///< docs: "number", "integer", "boolean", "string", ...
  std::string unit;            ///< docs: "m/s", "–"
  std::string allowed;         ///< docs: the accepted values
  std::string doc;             ///< docs: what it means
  std::optional<Range> range;  ///< numeric keys: the values accepted
  std::function<void(TableReader&, S&)> read;          ///< reads and checks it
  std::function<void(std::ostream&, const S&)> write;  ///< writes `name = value`
  std::function<std::string(const S&)> value;          ///< its value as TOML text
};

/// A number of S, in `range`.
template <class S>
Key<S> number(std::string name, double S::*m, std::string unit, Range range, std::string doc) {
  Key<S> k{name, "number", std::move(unit), range.text(), std::move(doc), range, {}, {}, {}};
  k.read = [name, m, range](TableReader& r, S& s) {
    if (r.read(name, s.*m)) r.expect(range.holds(s.*m), name, range.expectation(false));
  };
  k.value = [m](const S& s) { return formatTomlNumber(s.*m); };
  k.write = [name, v = k.value](std::ostream& out, const S& s) {
    out << name << " = " << v(s) << '\n';
  };
  return k;
}

/// An integer of S (int or long), in `range`.
template <class S, class I>
Key<S> integer(std::string name, I S::*m, std::string unit, Range range, std::string doc) {
  Key<S> k{name, "integer", std::move(unit), range.text(), std::move(doc), range, {}, {}, {}};
  k.read = [name, m, range](TableReader& r, S& s) {
    if (r.read(name, s.*m))
      r.expect(range.holds(static_cast<double>(s.*m)), name, range.expectation(true));
  };
  k.value = [m](const S& s) { return std::to_string(s.*m); };
  k.write = [name, v = k.value](std::ostream& out, const S& s) {
    out << name << " = " << v(s) << '\n';
  };
  return k;
}

/// A boolean of S.
template <class S>
Key<S> flag(std::string name, bool S::*m, std::string doc) {
  Key<S> k{name, "boolean", "–", "–", std::move(doc), std::nullopt, {}, {}, {}};
  k.read = [name, m](TableReader& r, S& s) { r.read(name, s.*m); };
  k.value = [m](const S& s) { return std::string(s.*m ? "true" : "false"); };
  k.write = [name, v = k.value](std::ostream& out, const S& s) {
    out << name << " = " << v(s) << '\n';
  };
  return k;
}

/// A string of S; `allowed` says what it must be (for the docs; the loader checks it).
template <class S>
Key<S> text(std::string name, std::string S::*m, std::string allowed, std::string doc) {
  Key<S> k{name, "string", "–", std::move(allowed), std::move(doc), std::nullopt, {}, {}, {}};
  k.read = [name, m](TableReader& r, S& s) { r.read(name, s.*m); };
  k.value = [m](const S& s) { return tomlQuoted(s.*m); };
  k.write = [name, v = k.value](std::ostream& out, const S& s) {
    out << name << " = " << v(s) << '\n';
  };
  return k;
}

/// An option of S, an enum spelt by `names` (parsed by `parse`, written by toString).
template <class S, class E, class Parse>
Key<S> choice(std::string name, E S::*m, Parse parse, std::vector<std::string> names,
              std::string doc) {
  std::string allowed;
  for (const std::string& n : names)
    allowed += (allowed.empty() ? "`" : ", `") + tomlQuoted(n) + "`";
  Key<S> k{name, "string", "–", allowed, std::move(doc), std::nullopt, {}, {}, {}};
  k.read = [name, m, parse, names](TableReader& r, S& s) { r.readEnum(name, s.*m, parse, names); };
  k.value = [m](const S& s) { return tomlQuoted(toString(s.*m)); };
  k.write = [name, v = k.value](std::ostream& out, const S& s) {
    out << name << " = " << v(s) << '\n';
  };
  return k;
}

/// Reads every key of `keys` into `s` (absent keys keep their defaults).
template <class S>
void readKeys(TableReader& reader, const std::vector<Key<S>>& keys, S& s) {
  for (const Key<S>& k : keys)
    k.read(reader, s);
}

/// Writes every key of `keys`, in table order.
template <class S>
void writeKeys(std::ostream& out, const std::vector<Key<S>>& keys, const S& s) {
  for (const Key<S>& k : keys)
    k.write(out, s);
}

/// The header of the docs' key tables.
inline constexpr const char* kKeyTableHeader =
    "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";

/// The rows of the docs' key table (kKeyTableHeader), the defaults read from a
/// default-constructed S.
template <class S>
std::string markdownRows(const std::vector<Key<S>>& keys) {
  const S defaults{};
  std::string out;
  for (const Key<S>& k : keys) {
    out += "| `" + k.name + "` | " + k.type + " | " + k.unit + " | `" + k.value(defaults) + "` | " +
           k.allowed + " | " + k.doc + " |\n";
  }
  return out;
}

}  // namespace slamsph::app
