#pragma once
// The fluid solvers' divergence guard (wcsph, dfsph): the box a fluid particle must stay in,
// and the error that stops a run when one leaves it or its state is not finite.
#include <string>
#include <utility>

#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

namespace solvo {
class Simulation;
}

namespace solvo::sph {

/// The simulation's domain, unbounded along periodic axes (particles leave and come back
/// there: the grid wraps them) and everywhere without a domain.
std::pair<Vec3, Vec3> guard_domain(const Simulation& sim);

/// Throws the DivergenceError for particle `bad` (an index into the particle set): which
/// solver, the step, the particle and its id, a non-finite position or velocity or where it
/// left [lo, hi], and `hint` (what may help).
[[noreturn]] void throw_divergence(const Simulation& sim, const std::string& solver, Index bad,
                                   Vec3 lo, Vec3 hi, const std::string& hint);

}  // namespace solvo::sph
