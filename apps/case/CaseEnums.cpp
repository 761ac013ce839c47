/// @file CaseEnums.cpp
#include "apps/case/CaseEnums.hpp"

#include <array>
#include <utility>

namespace slamsph::app {
namespace {

constexpr std::array<std::pair<LayoutKind, std::string_view>, 4> kLayoutNames{{
    {LayoutKind::Blocks, "blocks"},
    {LayoutKind::HalfDiscPolar, "half_disc_polar"},
    {LayoutKind::Graded, "graded"},
    {LayoutKind::HalfDiscLattice, "half_disc_lattice"},
}};

constexpr std::array<std::pair<DensityDiffusion, std::string_view>, 2> kDiffusionNames{{
    {DensityDiffusion::None, "none"},
    {DensityDiffusion::MolteniColagrossi, "molteni_colagrossi"},
}};

constexpr std::array<std::pair<RefinementZoneKind, std::string_view>, 2> kZoneNames{{
    {RefinementZoneKind::Disc, "disc"},
    {RefinementZoneKind::HullBand, "hull_band"},
}};
constexpr std::array<std::pair<ParticleShifting, std::string_view>, 3> kShiftingNames{{
    {ParticleShifting::None, "none"},
    {ParticleShifting::Sun2017, "sun2017"},
    {ParticleShifting::Lind2012, "lind2012"},
}};

constexpr std::array<std::pair<TankShape, std::string_view>, 3> kTankNames{{
    {TankShape::None, "none"},
    {TankShape::Rectangle, "rectangle"},
    {TankShape::HalfDisc, "half_disc"},
}};

constexpr std::array<std::pair<GhostPressureRule, std::string_view>, 2> kGhostPressureNames{{
    {GhostPressureRule::Copy, "copy"},
    {GhostPressureRule::Hydrostatic, "hydrostatic"},
}};

constexpr std::array<std::pair<PressureReference, std::string_view>, 3> kPressureReferenceNames{{
    {PressureReference::Auto, "auto"},
    {PressureReference::None, "none"},
    {PressureReference::Hydrostatic, "hydrostatic"},
}};

constexpr std::array<std::pair<RefinementFronts, std::string_view>, 2> kRefinementFrontsNames{{
    {RefinementFronts::Direct, "direct"},
    {RefinementFronts::Buffers, "buffers"},
}};

constexpr std::array<std::pair<TimeStepRule, std::string_view>, 2> kStepRuleNames{{
    {TimeStepRule::SoundPlusSpeed, "sound_plus_speed"},
    {TimeStepRule::Oger2006, "oger2006"},
}};

constexpr std::array<std::pair<TimeIntegrator, std::string_view>, 2> kIntegratorNames{{
    {TimeIntegrator::Rk3Ssp, "rk3_ssp"},
    {TimeIntegrator::Symplectic, "symplectic"},
}};

constexpr std::array<std::pair<HullShapeKind, std::string_view>, 3> kHullShapeNames{{
    {HullShapeKind::Wedge, "wedge"},
    {HullShapeKind::Cylinder, "cylinder"},
    {HullShapeKind::Polygon, "polygon"},
}};

constexpr std::array<std::pair<coupling::BodyBackend, std::string_view>, 2> kBodyBackendNames{{
    {coupling::BodyBackend::Dart, "dart"},
    {coupling::BodyBackend::NewtonEuler, "newton_euler"},
}};
constexpr std::array<std::pair<BodyMode, std::string_view>, 3> kBodyModeNames{{
    {BodyMode::Fixed, "fixed"},
    {BodyMode::Imposed, "imposed"},
    {BodyMode::Free, "free"},
}};

constexpr std::array<std::pair<SensorMethodConfig, std::string_view>, 2> kSensorMethodNames{{
    {SensorMethodConfig::ParticleSampling, "sampling"},
    {SensorMethodConfig::Kernel, "kernel"},
}};

constexpr std::array<std::pair<int, std::string_view>, 2> kSensorSideNames{{
    {1, "starboard"},
    {-1, "port"},
}};

constexpr std::array<std::pair<bool, std::string_view>, 2> kVelocityCsvSignNames{{
    {true, "down_positive"},
    {false, "up_positive"},
}};

constexpr std::array<std::pair<int, std::string_view>, 3> kDofNames{{
    {0, "x"},
    {1, "y"},
    {2, "theta"},
}};

template <class Table, class Enum>
std::string_view nameOf(const Table& table, Enum value) {
  for (const auto& [candidate, name] : table) {
    if (candidate == value) return name;
  }
  return "?";
}

template <class Enum, class Table>
std::optional<Enum> valueOf(const Table& table, std::string_view name) {
  for (const auto& [value, candidate] : table) {
    if (candidate == name) return value;
  }
  return std::nullopt;
}

template <class Table>
std::vector<std::string> namesOf(const Table& table) {
  std::vector<std::string> names;
  names.reserve(table.size());
  for (const auto& entry : table)
    names.emplace_back(entry.second);
  return names;
}

}  // namespace

std::string_view toString(LayoutKind layout) {
  return nameOf(kLayoutNames, layout);
}
std::string_view toString(DensityDiffusion diffusion) {
  return nameOf(kDiffusionNames, diffusion);
}
std::string_view toString(RefinementZoneKind zone) {
  return nameOf(kZoneNames, zone);
}
std::string_view toString(ParticleShifting shifting) {
  return nameOf(kShiftingNames, shifting);
}
std::string_view toString(TankShape shape) {
  return nameOf(kTankNames, shape);
}
std::string_view toString(GhostPressureRule rule) {
  return nameOf(kGhostPressureNames, rule);
}

std::string_view toString(RefinementFronts fronts) {
  return nameOf(kRefinementFrontsNames, fronts);
}
std::string_view toString(PressureReference reference) {
  return nameOf(kPressureReferenceNames, reference);
}
std::string_view toString(TimeStepRule rule) {
  return nameOf(kStepRuleNames, rule);
}
std::string_view toString(TimeIntegrator scheme) {
  return nameOf(kIntegratorNames, scheme);
}
std::string_view toString(HullShapeKind shape) {
  return nameOf(kHullShapeNames, shape);
}
std::string_view toString(coupling::BodyBackend backend) {
  return nameOf(kBodyBackendNames, backend);
}
std::string_view toString(BodyMode mode) {
  return nameOf(kBodyModeNames, mode);
}
std::string_view toString(SensorMethodConfig method) {
  return nameOf(kSensorMethodNames, method);
}
std::string_view sensorSideName(int side) {
  return nameOf(kSensorSideNames, side);
}
std::string_view velocityCsvSignName(bool down_positive) {
  return nameOf(kVelocityCsvSignNames, down_positive);
}

std::optional<LayoutKind> layoutKindFromString(std::string_view name) {
  return valueOf<LayoutKind>(kLayoutNames, name);
}
std::optional<DensityDiffusion> densityDiffusionFromString(std::string_view name) {
  return valueOf<DensityDiffusion>(kDiffusionNames, name);
}
std::optional<RefinementZoneKind> refinementZoneFromString(std::string_view name) {
  return valueOf<RefinementZoneKind>(kZoneNames, name);
}
std::optional<ParticleShifting> particleShiftingFromString(std::string_view name) {
  return valueOf<ParticleShifting>(kShiftingNames, name);
}
std::optional<TankShape> tankShapeFromString(std::string_view name) {
  return valueOf<TankShape>(kTankNames, name);
}
std::optional<GhostPressureRule> ghostPressureRuleFromString(std::string_view name) {
  return valueOf<GhostPressureRule>(kGhostPressureNames, name);
}

std::optional<RefinementFronts> refinementFrontsFromString(std::string_view name) {
  return valueOf<RefinementFronts>(kRefinementFrontsNames, name);
}
std::optional<PressureReference> pressureReferenceFromString(std::string_view name) {
  return valueOf<PressureReference>(kPressureReferenceNames, name);
}
std::optional<TimeStepRule> timeStepRuleFromString(std::string_view name) {
  return valueOf<TimeStepRule>(kStepRuleNames, name);
}
std::optional<TimeIntegrator> integratorFromString(std::string_view name) {
  return valueOf<TimeIntegrator>(kIntegratorNames, name);
}
std::optional<HullShapeKind> hullShapeKindFromString(std::string_view name) {
  return valueOf<HullShapeKind>(kHullShapeNames, name);
}
std::optional<coupling::BodyBackend> bodyBackendFromString(std::string_view name) {
  return valueOf<coupling::BodyBackend>(kBodyBackendNames, name);
}
std::optional<BodyMode> bodyModeFromString(std::string_view name) {
  return valueOf<BodyMode>(kBodyModeNames, name);
}
std::optional<SensorMethodConfig> sensorMethodFromString(std::string_view name) {
  return valueOf<SensorMethodConfig>(kSensorMethodNames, name);
}
std::optional<int> sensorSideFromString(std::string_view name) {
  return valueOf<int>(kSensorSideNames, name);
}
std::optional<bool> velocityCsvSignFromString(std::string_view name) {
  return valueOf<bool>(kVelocityCsvSignNames, name);
}

std::vector<std::string> layoutKindNames() {
  return namesOf(kLayoutNames);
}
std::vector<std::string> densityDiffusionNames() {
  return namesOf(kDiffusionNames);
}
std::vector<std::string> refinementZoneNames() {
  return namesOf(kZoneNames);
}
std::vector<std::string> particleShiftingNames() {
  return namesOf(kShiftingNames);
}
std::vector<std::string> tankShapeNames() {
  return namesOf(kTankNames);
}
std::vector<std::string> ghostPressureRuleNames() {
  return namesOf(kGhostPressureNames);
}
std::vector<std::string> refinementFrontsNames() {
  return namesOf(kRefinementFrontsNames);
}
std::vector<std::string> pressureReferenceNames() {
  return namesOf(kPressureReferenceNames);
}
std::vector<std::string> timeStepRuleNames() {
  return namesOf(kStepRuleNames);
}
std::vector<std::string> integratorNames() {
  return namesOf(kIntegratorNames);
}
std::vector<std::string> hullShapeKindNames() {
  return namesOf(kHullShapeNames);
}
std::vector<std::string> bodyBackendNames() {
  return namesOf(kBodyBackendNames);
}
std::vector<std::string> bodyModeNames() {
  return namesOf(kBodyModeNames);
}
std::vector<std::string> sensorMethodNames() {
  return namesOf(kSensorMethodNames);
}
std::vector<std::string> sensorSideNames() {
  return namesOf(kSensorSideNames);
}
std::vector<std::string> velocityCsvSignNames() {
  return namesOf(kVelocityCsvSignNames);
}
std::vector<std::string> bodyDofNames() {
  return namesOf(kDofNames);
}

}  // namespace slamsph::app
