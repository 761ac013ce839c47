#pragma once
/// @file TextUtil.hpp
/// Small text helpers shared by the readers of the app: a whole file, UTF-8 encoding.

#include <optional>
#include <string>

namespace slamsph::app {

/// The whole content of the file `path` (binary), or nothing when it cannot be opened.
std::optional<std::string> readTextFile(const std::string& path);

/// Appends code point `cp` (≤ 0x10FFFF) to `out` as UTF-8.
void appendUtf8(std::string& out, unsigned cp);

}  // namespace slamsph::app
