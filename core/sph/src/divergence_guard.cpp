#include "solvo/sph/divergence_guard.hpp"

#include <sstream>

#include "solvo/columns.hpp"
#include "solvo/error.hpp"
#include "solvo/simulation.hpp"

namespace solvo::sph {

std::pair<Vec3, Vec3> guard_domain(const Simulation& s) {
  if (!s.has_domain()) return {Vec3{-1e30f, -1e30f, -1e30f}, Vec3{1e30f, 1e30f, 1e30f}};
  Vec3 lo = s.domain_min(), hi = s.domain_max();
  for (int a = 0; a < 3; ++a)
    if (s.periodic(a)) at(lo, a) = -1e30f, at(hi, a) = 1e30f;
  return {lo, hi};
}

void throw_divergence(const Simulation& s, const std::string& solver, Index bad, Vec3 lo, Vec3 hi,
                      const std::string& hint) {
  const ParticleSet& ps = s.particles();
  const Vec3 x = ps.download(columns::position)[bad];
  const Vec3 v = ps.download(columns::velocity)[bad];
  const std::int32_t id = ps.download(columns::id)[bad];
  std::ostringstream m;
  m << solver << ": step " << s.step() << ", t = " << s.time() << " s: particle " << bad << " (id "
    << id << ") ";
  if (!isfinite(x) || !isfinite(v))
    m << "has a non-finite "
      << (!isfinite(x) ? "position " + to_string(x) : "velocity " + to_string(v));
  else
    m << "left the domain " << to_string(lo) << " .. " << to_string(hi) << " at position "
      << to_string(x) << " (velocity " << to_string(v) << ")";
  m << "; " << hint;
  throw DivergenceError(m.str());
}

}  // namespace solvo::sph
