#pragma once
/// @file AtomicFile.hpp
/// Whole-file replacement that a concurrent reader never sees half-written.

#include <string>

namespace slamsph::app {

/// Writes `contents` to `path` by writing a sibling temporary file and renaming it over `path`
/// (rename is atomic on POSIX file systems), so a reader sees either the old or the new file.
/// Throws std::runtime_error naming the path when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace slamsph::app
