#pragma once
/// @file TermSet.hpp
/// The registry of pair terms: which are always on, which are optional, and the dispatch that
/// compiles a pair loop for the set a case switches on.

#include "fluid/terms/Continuity18.hpp"
#include "fluid/terms/DensityDiffusionMolteni2009.hpp"
#include "fluid/terms/MonaghanViscosity14.hpp"
#include "fluid/terms/PairGeometry.hpp"
#include "fluid/terms/PressureGradient26.hpp"
#include "fluid/terms/RiemannDissipationZhang2017.hpp"

namespace slamsph::fluid::terms {

/// Terms of every run, in the order the pair loop applies them.
using AlwaysOn = TermList<Continuity18, PressureGradient26>;
/// Optional terms, each on when its `enabled(coefficients)` holds. A new term is added here.
/// Each combination is its own compiled loop (2^n of them), so a term that is off costs nothing.
using Optional =
    TermList<MonaghanViscosity14, DensityDiffusionMolteni2009, RiemannDissipationZhang2017>;

namespace detail {
template <class On, class Rest>
struct Select;
template <class... On>
struct Select<TermList<On...>, TermList<>> {
  template <class F>
  static void run(const TermCoefficients&, F&& f) {
    f(TermList<On...>{});
  }
};
template <class... On, class T, class... Rest>
struct Select<TermList<On...>, TermList<T, Rest...>> {
  template <class F>
  static void run(const TermCoefficients& k, F&& f) {
    if (T::enabled(k))
      Select<TermList<On..., T>, TermList<Rest...>>::run(k, f);
    else
      Select<TermList<On...>, TermList<Rest...>>::run(k, f);
  }
};
}  // namespace detail

/// Calls f(TermList<...>{}) with the always-on terms followed by the optional terms that `k`
/// switches on, in registry order.
template <class F>
void withEnabledTerms(const TermCoefficients& k, F&& f) {
  detail::Select<AlwaysOn, Optional>::run(k, f);
}

/// True when some term of the list reads PairGeometry::inv_den or overRhoSum.
template <class... Terms>
constexpr bool needsDenominator(TermList<Terms...>) {
  return (Terms::kNeedsDenominator || ...);
}

/// Applies every term of the list to one pair, in list order.
template <class... Terms, class Ri, class Rj, class Geometry>
inline void addTerms(TermList<Terms...>, const TermCoefficients& k, const Ri& ri, const Rj& rj,
                     const Geometry& g, PairAccum& a) {
  (Terms::add(k, ri, rj, g, a), ...);
}

/// Applies the momentum terms of the list (those with kMomentum) to one pair, in list order.
template <class... Terms, class Ri, class Rj, class Geometry>
inline void addMomentumTerms(TermList<Terms...>, const TermCoefficients& k, const Ri& ri,
                             const Rj& rj, const Geometry& g, PairAccum& a) {
  (
      [&] {
        if constexpr (Terms::kMomentum) Terms::add(k, ri, rj, g, a);
      }(),
      ...);
}

}  // namespace slamsph::fluid::terms
