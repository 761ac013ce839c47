#pragma once
/// @file ThreadWaitPolicy.hpp
/// How long OpenMP's idle threads spin before they sleep. GCC's OpenMP (libgomp) spins 300 000
/// times at every barrier by default: a run alone loses nothing by it, but two runs on a
/// 2-core machine then spin on each other's cores and each takes 3.5× as long as alone (instead
/// of 2×). A spin of 1 000 is as fast alone and keeps two at once within 1.7–1.9× of one alone
/// (docs/performance.md, "A shared machine"; `make bench` measures it).

namespace slamsph::app {

/// The spin count slamsph gives libgomp (GOMP_SPINCOUNT) when the user has set none.
inline constexpr const char* kDefaultSpinCount = "1000";

/// libgomp reads its environment when it is loaded, before main() runs: when neither
/// OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set, this sets GOMP_SPINCOUNT = kDefaultSpinCount and
/// executes this program again with the same arguments (same pid; once: the variable is then
/// set). Returns when nothing needs changing, or when the re-execution fails (the run then goes
/// on with libgomp's default). Call it first thing in main().
void applyThreadWaitPolicy(char** argv);

}  // namespace slamsph::app
