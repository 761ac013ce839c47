#pragma once
/// @file Version.hpp
namespace slamsph::app {
/// The project version (from CMake's project()).
const char* versionString();
}  // namespace slamsph::app
