/// @file SignalGuard.cpp
/// POSIX signal handlers that only set a flag.
#include "apps/run/SignalGuard.hpp"

#include <csignal>

namespace slamsph::app {
namespace {

/// The received signal; written only by the handler below, read by SignalGuard::pending().
volatile std::sig_atomic_t received = 0;

extern "C" void onStopSignal(int sig) {
  if (received != 0) {
    std::signal(sig, SIG_DFL);  // a second request: stop now
    std::raise(sig);
    return;
  }
  received = sig;
}

}  // namespace

SignalGuard::SignalGuard() {
  received = 0;
  previous_int_ = std::signal(SIGINT, onStopSignal);
  previous_term_ = std::signal(SIGTERM, onStopSignal);
}

SignalGuard::~SignalGuard() {
  std::signal(SIGINT, previous_int_ == SIG_ERR ? SIG_DFL : previous_int_);
  std::signal(SIGTERM, previous_term_ == SIG_ERR ? SIG_DFL : previous_term_);
}

int SignalGuard::pending() const {
  return received;
}

}  // namespace slamsph::app
