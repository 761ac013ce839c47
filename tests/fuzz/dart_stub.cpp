/// @file dart_stub.cpp
/// Stands in for the DART backend (coupling/DartBodyDynamics.cpp) in the fuzz build: the loader
/// links apps/BodyBuilder.cpp, whose buildBody() names makeDartBody(), but never builds a body's
/// dynamics, so reaching it while loading a case is itself a finding.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "coupling/BodyDynamics.hpp"

namespace slamsph::coupling {

/// Not reachable from the case loader: reports and aborts (libFuzzer then keeps the input).
std::unique_ptr<BodyDynamics> makeDartBody(const RigidBodySpec& /*spec*/) {
  std::fputs("fuzz_case_loader: the case loader built a DART body\n", stderr);
  std::abort();
}

}  // namespace slamsph::coupling
