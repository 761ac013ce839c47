#pragma once
/// @file toml_fuzz_config.hpp
/// toml++ settings of the fuzz build, included before every source (tests/fuzz/CMakeLists.txt).
///
/// The fuzz build compiles toml++ header-only and without NDEBUG, where its internal
/// TOML_ASSERT_ASSUME checks become assert(). One of them is wrong in toml++ 3.3: a malformed
/// table header such as `[#` or `[[[1]]]` reaches parse_key() with a character that its
/// precondition excludes (fixed upstream, marzer/tomlplusplus pull request 301), and the assert
/// aborts where the release library that slamsph links (packaged libtomlplusplus.so, built with
/// NDEBUG by gcc, for which TOML_ASSUME is a no-op) reports a normal parse_error. Turning
/// toml++'s asserts off here gives the packaged library's behaviour, without NDEBUG (under which
/// clang would turn the same checks into __builtin_assume, i.e. undefined behaviour).

/// toml++'s internal assertion: off, as in the packaged release library.
#define TOML_ASSERT(expr) static_assert(true)
/// toml++ compiled into the fuzz target (instrumented), not the packaged shared library.
#define TOML_HEADER_ONLY 1
