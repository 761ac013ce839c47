#pragma once
/// @file TextFile.hpp
/// A whole file as a string, for tests that compare or search outputs.

#include <string>

#include "apps/io/TextUtil.hpp"

namespace slamsph::test {

/// The bytes of file `path`; empty when it cannot be read (the assertion on it then fails).
inline std::string readText(const std::string& path) {
  return app::readTextFile(path).value_or("");
}

}  // namespace slamsph::test
