/// @file ThreadWaitPolicy.cpp
#include "apps/run/ThreadWaitPolicy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace slamsph::app {

void applyThreadWaitPolicy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) {
    return;  // the user's choice stands
  }
  if (::setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GOMP_SPINCOUNT");  // not re-executed: libgomp keeps what it read at load
}

}  // namespace slamsph::app
