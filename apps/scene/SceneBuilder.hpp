#pragma once
/// @file SceneBuilder.hpp
/// Turns a resolved case into the fluid solver's inputs.

#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "coupling/CoupledSystem.hpp"
#include "fluid/FluidSolver.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace slamsph::app {

/// Fluid parameters of a case (optional terms off where the case switches them off).
fluid::FluidParams fluidParams(const CaseConfig& cfg);
/// Tank walls of a case.
fluid::WallSet tankWalls(const CaseConfig& cfg);
/// Initial fluid particles of a case.
fluid::ParticleSet initialParticles(const CaseConfig& cfg);
/// The domain outside which fluid particles are removed.
fluid::DomainBox domainBox(const CaseConfig& cfg);
/// Builds the fluid solver of a case: tank walls, then one hull wall per body (same order);
/// fluid particles inside a hull are removed.
fluid::FluidSolver buildFluid(const CaseConfig& cfg,
                              const std::vector<coupling::CoupledBody>& bodies);
/// The same for a case without bodies (its bodies are ignored).
fluid::FluidSolver buildFluid(const CaseConfig& cfg);
/// Coupling options of a case (pressure integration with d = 5·h0, dry gap 2Δx0).
coupling::CouplingParams couplingParams(const CaseConfig& cfg);
/// The time integrator of `time.integrator`.
fluid::Integrator integrator(const CaseConfig& cfg);

}  // namespace slamsph::app
