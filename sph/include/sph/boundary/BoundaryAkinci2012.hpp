#pragma once
/// Single-layer boundary particles: static walls and moving bodies, after
///   N. Akinci, M. Ihmsen, G. Akinci, B. Solenthaler, M. Teschner,
///   "Versatile rigid-fluid coupling for incompressible SPH", ACM TOG 31(4)
///   (SIGGRAPH 2012) 62, doi:10.1145/2185520.2185558,
/// with the wall pressure extrapolated hydrostatically from the fluid, after
///   S. Adami, X.Y. Hu, N.A. Adams, "A generalized wall boundary condition
///   for smoothed particle hydrodynamics", J. Comput. Phys. 231 (2012)
///   7057-7075, doi:10.1016/j.jcp.2012.05.005.
///
/// What it answers, stage by stage (BoundaryModel.hpp):
///   density     sum_b psi_b W_ib                       Akinci eq. 6 (times rho0),
///               or its rate sum_b rho0 psi_b (v_i - v_b) . grad W_ib (the
///               continuity equation's boundary part: the summation's time derivative)
///   pressure    the wall's pressure p_b on fluid particle i, mirrored from
///               p_i and extrapolated along gravity, p_b = max(0, p_i +
///               rho_i g . (x_b - x_i)) (Adami eq. 27's gravity term); the
///               solver's pressure form turns (p_i, p_b) into a force
///   impulse     DFSPH's sum_b rho0 psi_b (s_i / rho_i) grad W_ib (Akinci eq. 10)
///   friction    nu_wall sum_b psi_b (v_b - v_i) lap W_ib (Mueller et al. 2003
///               eq. 14 against the wall), and the law of the wall (WallLaw.hpp)
///               on static walls
///   repulsion   a smooth short-range variant of Monaghan 1994's boundary
///               force (J. Comput. Phys. 110, 399-406): c0^2/(4 dx)
///               (1 - r/dx)^2 / r x_ib for r < dx, zero beyond, so fluid at its
///               lattice spacing never feels it; it stops a pressureless
///               particle (a splash, a film) from crossing the single layer
///   reactions   -m a_i(b) of every pair term on boundary particle b, gathered
///               per boundary particle (no scatter, thread-count independent),
///               summed per body into force and torque
///
/// Each boundary particle b has the volume psi_b = lambda / sum_k W_bk over
/// its own set's particles (Akinci eq. 4; calibrated, StaticBoundary.hpp).
/// Sums visit the static walls first, then the bodies, each in its
/// neighbour list's order.
///
/// Plain mirroring (p_b = p_i) made a wall facing down (the bottom of a
/// submerged body) push too hard: 1.12 rho0 g V on a box 6 dx tall; walls
/// only push (p_b >= 0): the classic EOS's negative pressures pulled fluid
/// through the single layer.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/Executor.hpp"
#include "sph/FluidParameters.hpp"
#include "sph/Neighborhood.hpp"
#include "sph/boundary/DynamicBoundary.hpp"
#include "sph/boundary/StaticBoundary.hpp"
#include "sph/boundary/WallLaw.hpp"
#include "sph/kernels/KernelSet.hpp"

namespace sph {

/// Which fluid particles feel the wall repulsion: a solver's choice, as a
/// type (the test folds away where it is constant):
///   bool repelled(std::size_t i, bool fromBody, const Neighborhood&) const;
/// Every particle, from walls and bodies (WCSPH: a pressureless particle
/// would slide through the single layer).
struct RepelEveryone {
  static constexpr bool repelled(std::size_t, bool, const Neighborhood&) { return true; }
};
/// Only droplets, particles with fewer fluid + boundary neighbours than
/// `below` (IncompressibleSettings::wallRepulsionBelow), and only from
/// static walls (DFSPH).
struct RepelDropletsFromWalls {
  std::size_t below;
  bool repelled(std::size_t i, bool fromBody, const Neighborhood& neighbors) const {
    return !fromBody && neighbors.count(i) < below;
  }
};

class BoundaryAkinci2012 {
 public:
  /// A boundary set as the passes see it; v == nullptr: static.
  struct SetView {
    const Vec3* x;
    const Real* psi;
    const Vec3* v;
    const Real* shear;  ///< wall-law weights (static walls); nullptr: none
    /// The model's own pressure of each particle [Pa] (BoundaryAdami2012);
    /// nullptr: each fluid particle mirrors its own (mirroredPressure).
    const Real* pressure = nullptr;
    /// DFSPH: this iteration's impulse s_b / rho_b of each particle's own
    /// density constraint (BoundaryAdami2012); nullptr: none (the impulse on
    /// the fluid is single-sided, Akinci eq. 10).
    const Real* impulse = nullptr;
  };
  using Views = std::array<SetView, Neighborhood::kSetCount>;

  /// The boundary terms on one fluid particle, as accelerations [m/s^2]
  /// except the pressure sum, which the solver subtracts.
  struct ForceTerms {
    Vec3 pressure = Vec3::Zero();       ///< sum_b wall(p_i, p_b) psi_b grad W_ib
    Vec3 repulsion = Vec3::Zero();      ///< strength sum_b weight(r) x_ib
    Vec3 friction = Vec3::Zero();       ///< nu_wall sum_b psi_b (v_b - v_i) lap W_ib
    Real wallLawWeight = 0;             ///< S_i = sum_b psi_b W_ib over wall-law walls
    Vec3 wallLawNormal = Vec3::Zero();  ///< sum_b psi_b W_ib x_ib over the same
  };

  /// Finalizes the walls' and the bodies' volumes for the kernels and dx of
  /// `parameters`. Throws std::invalid_argument for impossible settings.
  BoundaryAkinci2012(StaticBoundary walls, DynamicBoundary bodies, const FluidParameters& parameters,
                     const AnyKernelSet& kernels);
  BoundaryAkinci2012(BoundaryAkinci2012&&) = default;
  BoundaryAkinci2012& operator=(BoundaryAkinci2012&&) = default;

  const StaticBoundary& walls() const { return m_walls; }
  /// For a decomposition that shares the walls out (Decomposition::shareWalls).
  StaticBoundary& walls() { return m_walls; }
  DynamicBoundary& bodies() { return m_bodies; }
  const DynamicBoundary& bodies() const { return m_bodies; }
  Views views() const;

  // --- neighbours -------------------------------------------------------
  /// The fluid -> walls lists (walls binned once) and fluid -> bodies lists
  /// (bodies binned every step).
  void updateNeighbors(std::span<const Vec3> fluid, Real radius, const Executor& executor,
                       Neighborhood& neighbors) const;
  /// The largest squared speed of a boundary particle [m^2/s^2]: moving
  /// walls count as flow speed in the time step.
  double maxSpeedSquared(const Executor& executor) const;

  // The per-pair terms take x_i and v_i by value on purpose: in registers,
  // not reloaded through a reference in every pair (callgrind: 1.7 % fewer
  // instructions per step, docs/validation.md).
  // NOLINTBEGIN(performance-unnecessary-value-param)
  // --- density ----------------------------------------------------------
  /// sum_b psi_b W_ib [1]; the density adds rho0 times it.
  template <class Kernels>
  [[gnu::always_inline]] Real densitySum(const Views& views, std::size_t i, Vec3 xi, const Kernels& kernels,
                                         const Neighborhood& neighbors) const;

  /// sum_b rho0 psi_b (v_i - v_b) . grad W_ib [kg/m^3/s]: the boundary's part
  /// of D rho_i / Dt, the time derivative of rho0 densitySum at fixed psi.
  template <class Kernels>
  [[gnu::always_inline]] Real continuityRate(const Views& views, std::size_t i, Vec3 xi, Vec3 vi,
                                             const Kernels& kernels, const Neighborhood& neighbors) const;

  // --- forces -----------------------------------------------------------
  /// The boundary terms on fluid particle i (see ForceTerms). `term` is the
  /// solver's pressure form (Term::kWalls false: no pressure term); with
  /// kViscous the friction.
  template <bool kViscous, class Term, class Repulsion, class Kernels>
  [[gnu::always_inline]] ForceTerms forceTerms(const Views& views, std::size_t i, Vec3 xi, Vec3 vi, Real pi, Real rhoi,
                                               const Term& term, const Repulsion& repulsion, const Kernels& kernels,
                                               const Neighborhood& neighbors) const;
  /// Called before a force pass with `term` over the fluid (x, rho, p: its
  /// own particles, no ghosts): here only the wall law's storage.
  template <class Term, class Kernels>
  void beginForces(const Term& /*term*/, std::span<const Vec3> x, std::span<const Real> /*rho*/,
                   std::span<const Real> /*p*/, const Kernels& /*kernels*/, Neighborhood& /*neighbors*/,
                   const Executor& /*executor*/) {
    if (m_wallLaw) m_wallShear.assign(x.size(), Vec3::Zero());
  }
  /// The law of the wall's shear on particle i, subtracted from `ai`; keeps
  /// it for the walls' reaction.
  [[gnu::always_inline]] void applyWallLaw(std::size_t i, Vec3 vi, Real weight, Vec3 normal, Vec3& ai) {
    if (weight > 0) applyWallShear(i, vi, weight, normal, ai);
  }

  // --- reactions --------------------------------------------------------
  /// Whether reactions() also records the fluid's force on every static wall
  /// particle (wallForces()); bodies' reactions are always gathered.
  void setRecordWallForces(bool on) { m_recordWallForces = on; }
  bool recordsWallForces() const { return m_recordWallForces; }
  /// The reaction -m a_i(b) of the explicit terms (the force pass with
  /// `term`) on every boundary particle that needs it: the walls' when
  /// recording (stamped `step`, the step being taken), the bodies'.
  template <class Term, class Repulsion, class Kernels>
  void gatherReactions(const Term& term, const Repulsion& repulsion, std::span<const Vec3> x, std::span<const Vec3> v,
                       std::span<const Real> rho, std::span<const Real> p, Real mass, const Kernels& kernels,
                       Neighborhood& neighbors, const Executor& executor, std::uint64_t step);
  /// Sums each body's particle reactions into its force and torque.
  void sumBodyLoads() { m_bodies.sumReactions(m_bodyForces); }
  /// Force [N] on each static wall particle, as of step wallForcesStep().
  std::span<const Vec3> wallForces() const { return m_wallForces; }
  std::uint64_t wallForcesStep() const { return m_wallForcesStep; }
  /// Checkpoints: the recorded wall forces of the last step.
  void restoreWallForces(std::vector<Vec3> forces, std::uint64_t step);

  // --- DFSPH (Bender & Koschier 2017) -----------------------------------
  /// Whether the boundary particles carry density constraints of their own
  /// in DFSPH's solves (BoundaryAdami2012): not here.
  static constexpr bool kWallConstraints = false;
  /// grad W of every boundary pair of a step, in the neighbour lists' order.
  using GradientCache = std::array<std::vector<Vec3>, Neighborhood::kSetCount>;
  void resizeGradients(GradientCache& cache, const Neighborhood& neighbors) const;
  /// Adds sum_b rho0 psi_b grad W_ib to `sum` (fluid terms already in it)
  /// and stores each grad W_ib in `cache`.
  template <class Kernels>
  [[gnu::always_inline]] void addGradients(const Views& views, std::size_t i, Vec3 xi, const Kernels& kernels,
                                           const Neighborhood& neighbors, GradientCache& cache, Vec3& sum) const;
  /// Adds the impulse's boundary part sum_b rho0 psi_b (s_i + q_b) grad W_ib
  /// to `dv`, with s_i here particle i's impulse over its density and q_b
  /// the boundary particle's own (SetView::impulse; 0 where none).
  [[gnu::always_inline]] void addImpulse(const Views& views, std::size_t i, Real si, const Neighborhood& neighbors,
                                         const GradientCache& cache, Vec3& dv) const;
  /// Adds sum_b rho0 psi_b (v_i - v_b) . grad W_ib to `rate`.
  [[gnu::always_inline]] void addDensityRate(const Views& views, std::size_t i, Vec3 vi, const Neighborhood& neighbors,
                                             const GradientCache& cache, Real& rate) const;
  /// Adds the reaction of the step's pressure impulses over dt,
  /// m rho0 psi_b (S_i / rho_i) grad W_ib with S_i / dt = pressureOverDt(i),
  /// to the walls' (when recording) and the bodies' reactions.
  template <class Kernels, class PressureOverDt>
  void addImpulseReactions(std::span<const Vec3> x, std::span<const Real> rho, Real mass, const Kernels& kernels,
                           Neighborhood& neighbors, const Executor& executor, PressureOverDt&& pressureOverDt);

 protected:
  /// The law of the wall's shear where particle i touches wall-law walls.
  void applyWallShear(std::size_t i, Vec3 vi, Real weight, Vec3 normal, Vec3& ai);
  /// Hydrostatic extrapolation of the fluid pressure p_i at x_i to the wall
  /// particle at x_b (Adami et al. 2012, eq. 27, gravity term); walls only push.
  static Real mirroredPressure(Real pi, Real rhoi, const Vec3& gravity, const Vec3& xi, const Vec3& xb) {
    return std::max(Real(0), pi + rhoi * gravity.dot(xb - xi));
  }
  /// The repulsion's weight (1 - r/dx)^2 / r for r < dx [1/m].
  static Real repulsionWeight(Real r, Real range) {
    if (r >= range || r <= Real(0)) return Real(0);
    const Real s = Real(1) - r / range;
    return s * s / r;
  }
  template <class Term, class Repulsion, class Kernels>
  void gatherSet(std::size_t set, const Term& term, const Repulsion& repulsion, std::span<const Vec3> x,
                 std::span<const Vec3> v, std::span<const Real> rho, std::span<const Real> p, Real mass,
                 const Kernels& kernels, Neighborhood& neighbors, const Executor& executor, std::vector<Vec3>& out);

  StaticBoundary m_walls;
  DynamicBoundary m_bodies;
  Real m_restDensity;
  Real m_wallViscosity;
  Vec3 m_gravity;
  Real m_repulsionStrength;  ///< c0^2 / (4 dx) [m/s^2 per m], 0 when off
  Real m_repulsionRange;     ///< dx [m]
  /// The law of the wall: S_flat, u_tau^2 / u as a function of u, and each
  /// fluid particle's u_tau^2 / (dx S_flat) t_i of the last force pass, so
  /// that a_i = -S_i times it and the wall particle b takes m psi_b W_ib times it.
  bool m_wallLaw = false;
  double m_wallLawFlatSum = 0;
  double m_wallLawShearScale = 0;
  WallShearTable m_wallShearTable;
  std::vector<Vec3> m_wallShear;

  bool m_recordWallForces = false;
  std::vector<Vec3> m_wallForces;
  std::uint64_t m_wallForcesStep = 0;
  std::vector<Vec3> m_bodyForces;  ///< reaction on each body particle
  /// Each set's own boundary pressures (SetView::pressure) where a derived
  /// model computes them; empty: mirrored.
  std::array<std::vector<Real>, Neighborhood::kSetCount> m_ownPressures;
  /// Each set's impulses s_b / rho_b of the iteration (SetView::impulse)
  /// where a derived model solves for them; empty: none.
  std::array<std::vector<Real>, Neighborhood::kSetCount> m_ownImpulses;
};

// --- templates ------------------------------------------------------------

template <class Kernels>
inline Real BoundaryAkinci2012::densitySum(const Views& views, std::size_t i, Vec3 xi, const Kernels& kernels,
                                           const Neighborhood& neighbors) const {
  const auto& w = kernels.density;
  Real sum = 0;
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    if (!list) continue;
    const SetView& set = views[s];
    for (const std::uint32_t b : list->of(i)) sum += set.psi[b] * w.value((xi - set.x[b]).norm());
  }
  return sum;
}

template <class Kernels>
inline Real BoundaryAkinci2012::continuityRate(const Views& views, std::size_t i, Vec3 xi, Vec3 vi,
                                               const Kernels& kernels, const Neighborhood& neighbors) const {
  const auto& gradW = kernels.gradient;
  Real sum = 0;
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    if (!list) continue;
    const SetView& set = views[s];
    for (const std::uint32_t b : list->of(i)) {
      const Vec3 rib = xi - set.x[b];
      const Vec3 relative = set.v ? Vec3(vi - set.v[b]) : vi;
      sum += set.psi[b] * relative.dot(gradW.gradient(rib, rib.norm()));
    }
  }
  return m_restDensity * sum;
}

template <bool kViscous, class Term, class Repulsion, class Kernels>
inline BoundaryAkinci2012::ForceTerms BoundaryAkinci2012::forceTerms(const Views& views, std::size_t i, Vec3 xi,
                                                                     Vec3 vi, Real pi, Real rhoi, const Term& term,
                                                                     const Repulsion& repulsion, const Kernels& kernels,
                                                                     const Neighborhood& neighbors) const {
  const auto& gradW = kernels.gradient;
  const auto& viscW = kernels.viscosity;
  const bool wallLaw = m_wallLaw;
  const Vec3 gravity = m_gravity;
  const Real range = m_repulsionRange;
  ForceTerms terms;
  Vec3 repulsionSum = Vec3::Zero();  // sum_b (1 - r/dx)^2 / r x_ib
  Vec3 frictionSum = Vec3::Zero();   // sum_b psi_b (v_b - v_i) lap W_ib
  const bool repelledByWalls = repulsion.repelled(i, false, neighbors);
  const bool repelledByBodies = repulsion.repelled(i, true, neighbors);
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    if (!list) continue;
    const SetView& set = views[s];
    for (const std::uint32_t b : list->of(i)) {
      const Vec3 rib = xi - set.x[b];
      const Real r = rib.norm();
      if (wallLaw && set.shear && set.shear[b] > 0) {
        const Real weight = set.shear[b] * set.psi[b] * kernels.density.value(r);
        terms.wallLawWeight += weight;
        terms.wallLawNormal += weight * rib;
      }
      if constexpr (Term::kWalls) {
        const Real pb = set.pressure ? set.pressure[b] : mirroredPressure(pi, rhoi, gravity, xi, set.x[b]);
        terms.pressure += (term.wall(pi, rhoi, pb) * set.psi[b]) * gradW.gradient(rib, r);
      }
      if (set.v ? repelledByBodies : repelledByWalls) repulsionSum += repulsionWeight(r, range) * rib;
      if constexpr (kViscous) {
        const Vec3 relative = set.v ? Vec3(set.v[b] - vi) : Vec3(-vi);
        frictionSum += (set.psi[b] * viscW.laplacian(r)) * relative;
      }
    }
  }
  terms.repulsion = m_repulsionStrength * repulsionSum;
  if constexpr (kViscous) terms.friction = m_wallViscosity * frictionSum;
  return terms;
}

template <class Term, class Repulsion, class Kernels>
void BoundaryAkinci2012::gatherReactions(const Term& term, const Repulsion& repulsion, std::span<const Vec3> x,
                                         std::span<const Vec3> v, std::span<const Real> rho, std::span<const Real> p,
                                         Real mass, const Kernels& kernels, Neighborhood& neighbors,
                                         const Executor& executor, std::uint64_t step) {
  if (m_recordWallForces) {
    gatherSet<Term, Repulsion, Kernels>(Neighborhood::kWalls, term, repulsion, x, v, rho, p, mass, kernels, neighbors,
                                        executor, m_wallForces);
    m_wallForcesStep = step;
  }
  if (!m_bodies.empty())
    gatherSet<Term, Repulsion, Kernels>(Neighborhood::kBodies, term, repulsion, x, v, rho, p, mass, kernels, neighbors,
                                        executor, m_bodyForces);
}

template <class Term, class Repulsion, class Kernels>
void BoundaryAkinci2012::gatherSet(std::size_t set, const Term& term, const Repulsion& repulsion,
                                   std::span<const Vec3> x, std::span<const Vec3> v, std::span<const Real> rho,
                                   std::span<const Real> p, Real mass, const Kernels& kernels, Neighborhood& neighbors,
                                   const Executor& executor, std::vector<Vec3>& out) {
  const SetView view = views()[set];
  const std::size_t count = set == Neighborhood::kWalls ? m_walls.size() : m_bodies.size();
  const NeighborList& t = neighbors.transposed(set, count);
  const Real m = mass;
  const Real nuWall = m_wallViscosity;
  const bool fromBody = view.v != nullptr;
  const bool wallLaw = view.shear && !m_wallShear.empty();  // static walls only
  out.resize(count);
  executor.forEach(count, [&](std::size_t b) {
    Vec3 force = Vec3::Zero();
    for (const std::uint32_t i : t.of(b)) {
      const Vec3 rib = x[i] - view.x[b];
      const Real r = rib.norm();
      // Reaction -m a_i(b) of the pressure, repulsion, friction and wall-law terms.
      if constexpr (Term::kWalls) {
        const Real pb = view.pressure ? view.pressure[b] : mirroredPressure(p[i], rho[i], m_gravity, x[i], view.x[b]);
        force += (m * term.wall(p[i], rho[i], pb) * view.psi[b]) * kernels.gradient.gradient(rib, r);
      }
      if (repulsion.repelled(i, fromBody, neighbors))
        force -= (m * m_repulsionStrength * repulsionWeight(r, m_repulsionRange)) * rib;
      if (nuWall > 0) {
        const Vec3 relative = view.v ? Vec3(view.v[b] - v[i]) : Vec3(-v[i]);
        force -= (m * nuWall * view.psi[b] * kernels.viscosity.laplacian(r)) * relative;
      }
      if (wallLaw) force += (m * view.shear[b] * view.psi[b] * kernels.density.value(r)) * m_wallShear[i];
    }
    out[b] = force;
  });
}

template <class Kernels>
inline void BoundaryAkinci2012::addGradients(const Views& views, std::size_t i, Vec3 xi, const Kernels& kernels,
                                             const Neighborhood& neighbors, GradientCache& cache, Vec3& sum) const {
  const auto& gradW = kernels.gradient;
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    if (!list) continue;
    const SetView& set = views[s];
    Vec3* gradients = cache[s].data() + list->offsets[i];
    for (const std::uint32_t b : list->of(i)) {
      const Vec3 rib = xi - set.x[b];
      const Vec3 gradient = gradW.gradient(rib, rib.norm());
      *gradients++ = gradient;
      sum += (m_restDensity * set.psi[b]) * gradient;
    }
  }
}

inline void BoundaryAkinci2012::addImpulse(const Views& views, std::size_t i, Real si, const Neighborhood& neighbors,
                                           const GradientCache& cache, Vec3& dv) const {
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    if (!list) continue;
    const SetView& set = views[s];
    const Vec3* gradients = cache[s].data() + list->offsets[i];
    if (set.impulse) {
      for (const std::uint32_t b : list->of(i))
        dv += (m_restDensity * set.psi[b] * (si + set.impulse[b])) * *gradients++;
    } else if (si != Real(0)) {
      for (const std::uint32_t b : list->of(i)) dv += (m_restDensity * set.psi[b] * si) * *gradients++;
    }
  }
}

inline void BoundaryAkinci2012::addDensityRate(const Views& views, std::size_t i, Vec3 vi,
                                               const Neighborhood& neighbors, const GradientCache& cache,
                                               Real& rate) const {
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    if (!list) continue;
    const SetView& set = views[s];
    const Vec3* gradients = cache[s].data() + list->offsets[i];
    for (const std::uint32_t b : list->of(i)) {
      const Vec3 relative = set.v ? Vec3(vi - set.v[b]) : vi;
      rate += m_restDensity * set.psi[b] * relative.dot(*gradients++);
    }
  }
}

template <class Kernels, class PressureOverDt>
void BoundaryAkinci2012::addImpulseReactions(std::span<const Vec3> x, std::span<const Real> rho, Real mass,
                                             const Kernels& kernels, Neighborhood& neighbors, const Executor& executor,
                                             PressureOverDt&& pressureOverDt) {
  const Real m = mass, rho0 = m_restDensity;
  auto add = [&](std::size_t set, std::vector<Vec3>& out) {
    const SetView view = views()[set];
    const NeighborList& t = neighbors.transposed(set, out.size());
    executor.forEach(out.size(), [&](std::size_t b) {
      Vec3 force = Vec3::Zero();
      for (const std::uint32_t i : t.of(b)) {
        const Vec3 rib = x[i] - view.x[b];
        force += (m * rho0 * view.psi[b] * pressureOverDt(i) / rho[i]) * kernels.gradient.gradient(rib, rib.norm());
      }
      out[b] += force;
    });
  };
  if (m_recordWallForces) add(Neighborhood::kWalls, m_wallForces);
  if (!m_bodies.empty()) add(Neighborhood::kBodies, m_bodyForces);
}

// NOLINTEND(performance-unnecessary-value-param)

}  // namespace sph
