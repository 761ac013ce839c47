#pragma once
/// @file CaseEnums.hpp
/// The case-file spelling of each option enum of CaseConfig, both ways.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/case/CaseConfig.hpp"

namespace slamsph::app {

/// Case-file name of a layout: "blocks", "half_disc_polar", "graded" or "half_disc_lattice".
std::string_view toString(LayoutKind layout);
/// Case-file name of a density diffusion: "none" or "molteni_colagrossi".
std::string_view toString(DensityDiffusion diffusion);
/// Case-file name of a particle shifting: "none", "sun2017" or "lind2012".
std::string_view toString(ParticleShifting shifting);
/// Case-file name of a refinement zone kind.
std::string_view toString(RefinementZoneKind zone);
/// Case-file name of a tank shape: "none", "rectangle" or "half_disc".
std::string_view toString(TankShape shape);
/// Case-file name of a ghost pressure rule: "copy" or "hydrostatic".
std::string_view toString(GhostPressureRule rule);
/// Case-file name of a refinement-front coupling: "direct" or "buffers".
std::string_view toString(RefinementFronts fronts);
/// Case-file name of a pressure reference: "auto", "none" or "hydrostatic".
std::string_view toString(PressureReference reference);
/// Case-file name of a time-step rule: "sound_plus_speed" or "oger2006".
std::string_view toString(TimeStepRule rule);
/// Case-file name of a time integrator.
std::string_view toString(TimeIntegrator scheme);
/// Case-file name of a hull shape: "wedge", "cylinder" or "polygon".
std::string_view toString(HullShapeKind shape);
/// Case-file name of a body mode: "fixed", "imposed" or "free".
/// The case-file name of a body backend ("dart", "newton_euler").
std::string_view toString(coupling::BodyBackend backend);
/// The case-file name of a body mode.
std::string_view toString(BodyMode mode);
/// Case-file name of a sensor method: "sampling" or "kernel".
std::string_view toString(SensorMethodConfig method);
/// Case-file name of a sensor side: "starboard" (+1) or "port" (−1); "?" for other values.
std::string_view sensorSideName(int side);
/// Case-file name of the sign of a 2-column velocity CSV: "down_positive" or "up_positive".
std::string_view velocityCsvSignName(bool down_positive);

/// The layout spelled `name`, or nothing when no layout has that name.
std::optional<LayoutKind> layoutKindFromString(std::string_view name);
/// The density diffusion spelled `name`, or nothing.
std::optional<DensityDiffusion> densityDiffusionFromString(std::string_view name);
/// The particle shifting spelled `name`, or nothing.
std::optional<ParticleShifting> particleShiftingFromString(std::string_view name);
/// RefinementZoneKind from its case-file name, or nothing.
std::optional<RefinementZoneKind> refinementZoneFromString(std::string_view name);
/// The tank shape spelled `name`, or nothing.
std::optional<TankShape> tankShapeFromString(std::string_view name);
/// The ghost pressure rule spelled `name`, or nothing.
std::optional<GhostPressureRule> ghostPressureRuleFromString(std::string_view name);
/// The refinement-front coupling spelled `name`, or nothing.
std::optional<RefinementFronts> refinementFrontsFromString(std::string_view name);
/// The pressure reference spelled `name`, or nothing.
std::optional<PressureReference> pressureReferenceFromString(std::string_view name);
/// The time-step rule spelled `name`, or nothing.
std::optional<TimeStepRule> timeStepRuleFromString(std::string_view name);
/// The integrator called `name`, if any.
std::optional<TimeIntegrator> integratorFromString(std::string_view name);
/// The hull shape spelled `name`, or nothing.
std::optional<HullShapeKind> hullShapeKindFromString(std::string_view name);
/// The body mode spelled `name`, or nothing.
/// The body backend named `name`, if any.
std::optional<coupling::BodyBackend> bodyBackendFromString(std::string_view name);
/// The body mode named `name`, if any.
std::optional<BodyMode> bodyModeFromString(std::string_view name);
/// The sensor method spelled `name`, or nothing.
std::optional<SensorMethodConfig> sensorMethodFromString(std::string_view name);
/// The sensor side spelled `name` (+1 starboard, −1 port), or nothing.
std::optional<int> sensorSideFromString(std::string_view name);
/// True for "down_positive", false for "up_positive", nothing for other names.
std::optional<bool> velocityCsvSignFromString(std::string_view name);

/// Every case-file name of LayoutKind, in declaration order.
std::vector<std::string> layoutKindNames();
/// Every case-file name of DensityDiffusion, in declaration order.
std::vector<std::string> densityDiffusionNames();
/// Every case-file name of ParticleShifting, in declaration order.
std::vector<std::string> particleShiftingNames();
/// Every case-file name of RefinementZoneKind, in declaration order.
std::vector<std::string> refinementZoneNames();
/// Every case-file name of TankShape, in declaration order.
std::vector<std::string> tankShapeNames();
/// Every case-file name of GhostPressureRule, in declaration order.
std::vector<std::string> ghostPressureRuleNames();
/// Every case-file name of RefinementFronts, in declaration order.
std::vector<std::string> refinementFrontsNames();
/// Every case-file name of PressureReference, in declaration order.
std::vector<std::string> pressureReferenceNames();
/// Every case-file name of TimeStepRule, in declaration order.
std::vector<std::string> timeStepRuleNames();
/// Every case-file name of TimeIntegrator, in declaration order.
std::vector<std::string> integratorNames();
/// Every case-file name of HullShapeKind, in declaration order.
std::vector<std::string> hullShapeKindNames();
/// Every case-file name of BodyMode, in declaration order.
/// Names of the body backends.
std::vector<std::string> bodyBackendNames();
/// Names of the body modes.
std::vector<std::string> bodyModeNames();
/// Every case-file name of SensorMethodConfig, in declaration order.
std::vector<std::string> sensorMethodNames();
/// The sensor side names: "starboard", "port".
std::vector<std::string> sensorSideNames();
/// The velocity CSV sign names: "down_positive", "up_positive".
std::vector<std::string> velocityCsvSignNames();
/// The degree-of-freedom names of `body.dofs`: "x", "y", "theta".
std::vector<std::string> bodyDofNames();

}  // namespace slamsph::app
