#pragma once
/// @file CaseSchema.hpp
/// The keys of each case-file section (Schema.hpp): reading, writing and the docs' tables.

#include <string>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/case/Schema.hpp"

namespace slamsph::app {

/// `[fluid]` (its scalar keys; `[[fluid.block]]` is read by the loader).
const std::vector<Key<FluidConfig>>& fluidKeys();
/// `[physics]`.
const std::vector<Key<PhysicsConfig>>& physicsKeys();
/// `[tank]`.
const std::vector<Key<TankConfig>>& tankKeys();
/// `[time]`.
const std::vector<Key<TimeConfig>>& timeKeys();
/// `[neighbours]`.
const std::vector<Key<NeighbourConfig>>& neighbourKeys();
/// `[loads]`.
const std::vector<Key<LoadsConfig>>& loadsKeys();
/// `[body.hull]` keys of shape "wedge".
const std::vector<Key<WedgeHullConfig>>& wedgeKeys();
/// `[body.hull]` keys of shape "cylinder".
const std::vector<Key<CylinderHullConfig>>& cylinderKeys();
/// `[body.hull]` keys of shape "polygon" (the loader resolves and checks the path).
const std::vector<Key<PolygonHullConfig>>& polygonKeys();
/// `[output]`.
const std::vector<Key<OutputConfig>>& outputKeys();
/// `[run]`.
const std::vector<Key<RunConfig>>& runKeys();
/// `[[refinement]]` (one zone).
const std::vector<Key<RefinementZoneConfig>>& refinementKeys();

/// A generated table of docs/case-format.md: its name (the marker `<!-- keys:NAME -->`) and rows.
struct SchemaTable {
  std::string name;  ///< section name, e.g. "physics"
  std::string rows;  ///< markdown rows, one per key
};
/// Every generated table, in the order of docs/case-format.md.
std::vector<SchemaTable> schemaTables();

}  // namespace slamsph::app
