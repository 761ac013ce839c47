#pragma once
/// @file SignalGuard.hpp
/// SIGINT / SIGTERM as a request to stop a run at the end of the current step.
///
/// The one piece of process-wide mutable state in slamsph: a signal handler can only talk to
/// the program through a `volatile std::sig_atomic_t`, so the flag lives in SignalGuard.cpp and
/// nothing else reads or writes it.

namespace slamsph::app {

/// While alive, SIGINT and SIGTERM set a flag instead of killing the process; the previous
/// handlers come back when it is destroyed. A second signal of the same kind while the flag is
/// set is left to the default action (the user insists).
class SignalGuard {
 public:
  /// Installs the handlers and clears the flag.
  SignalGuard();
  /// Restores the previous handlers.
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  /// The signal received since construction (SIGINT or SIGTERM), or 0.
  int pending() const;

 private:
  using Handler = void (*)(int);
  Handler previous_int_ = nullptr;
  Handler previous_term_ = nullptr;
};

}  // namespace slamsph::app
