#pragma once
/// @file CaseOverrides.hpp
/// Command-line `--set key.path=value` overrides of a parsed case file.

#include <string>
#include <vector>

#include <toml++/toml.h>

namespace slamsph::app {

/// Writes each override `key.path=value` into `root`, creating missing tables, and returns the
/// dotted keys that were set (in order). The value is read as a TOML value (`3`, `1e-3`, `true`,
/// `"text"`, `[1, 2]`); text that is not one is taken as a string. An element of an array of
/// tables is reached by its name, `body.NAME.KEY`, `body.NAME.hull.KEY`, `sensor.NAME.KEY`
/// (the name a `[[body]]` or `[[sensor]]` has, or the loader's default `body`, `body2`, `P1`),
/// or by its index, `body[0].KEY`; its key is returned as the loader names it (`body[1].x_m`).
/// Throws CaseError (file `--set`, line 0) for a malformed override, an unknown element or a path
/// through a non-table. Whether each key is known is checked later, when the case is read.
std::vector<std::string> applyOverrides(toml::table& root,
                                        const std::vector<std::string>& overrides);

}  // namespace slamsph::app
