#pragma once
/// @file CaseError.hpp
/// The error raised for an unreadable or invalid case file or `--set` override.

#include <stdexcept>
#include <string>

namespace slamsph::app {

/// Where a case value came from and what is wrong with it (parameter struct of CaseError).
struct CaseErrorInfo {
  std::string file;     ///< case file path, or `--set` for a command-line override
  int line = 0;         ///< 1-based line in the file (0: unknown)
  std::string key;      ///< dotted key path such as `fluid.h0_m` (empty: not about one key)
  std::string message;  ///< what is wrong / what was expected
};

/// A case file or override that cannot be used; `what()` reads `FILE:LINE: key 'KEY': MESSAGE`
/// (`:LINE` is left out when the line is unknown, `key 'KEY': ` when there is no key).
class CaseError : public std::runtime_error {
 public:
  /// Builds the error and its formatted `what()` text.
  explicit CaseError(CaseErrorInfo info);

  /// Case file path, or `--set`.
  const std::string& file() const noexcept { return info_.file; }
  /// 1-based line (0: unknown).
  int line() const noexcept { return info_.line; }
  /// Dotted key path (may be empty).
  const std::string& key() const noexcept { return info_.key; }
  /// The bare message, without location.
  const std::string& message() const noexcept { return info_.message; }

 private:
  CaseErrorInfo info_;
};

/// `value` with 6 significant digits, for messages (`0.294338`, `1`).
std::string shortNumber(double value);

}  // namespace slamsph::app
