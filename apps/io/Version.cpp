/// @file Version.cpp
/// Version string of the build.
#include "apps/io/Version.hpp"

namespace slamsph::app {
const char* versionString() {
  return SLAMSPH_VERSION;
}
}  // namespace slamsph::app
