#pragma once
/// Dummy wall particles with their own pressure, after
///   S. Adami, X.Y. Hu, N.A. Adams, "A generalized wall boundary condition
///   for smoothed particle hydrodynamics", J. Comput. Phys. 231 (2012)
///   7057-7075, doi:10.1016/j.jcp.2012.05.005.
///
/// Walls and box bodies are sampled in as many layers at the fluid's spacing
/// as the kernel's support reaches (FluidParameters::wallLayers(): 2 for
/// r_c = 2 dx, 3 up to 3 dx), each particle with the lattice volume dx^3, so
/// a fluid particle next to a wall sees a full support of "matter". Every
/// dummy particle b carries one pressure for all its fluid neighbours, the
/// Shepard average of theirs extrapolated along gravity (Adami eq. 27):
///
///   p_b = max(0, sum_f (p_f + rho_f g . (x_b - x_f)) W_bf / sum_f W_bf),
///
/// and 0 where no fluid is in reach. The solver's pressure form takes it as
/// the wall pressure in place of the per-pair mirror of BoundaryAkinci2012
/// (density rho_i for the dummy, as that mirror: Adami's eq. 28 density
/// differs from it by p_b / (7 B) = p_b / (rho0 c0^2) at most, 0.6 % at 1 m of
/// depth and c0 = 40 m/s). Walls only push (p_b >= 0), as in the single-layer model.
///
/// Everything else (density sums, friction, repulsion, reactions, the law
/// of the wall) is BoundaryAkinci2012's with the lattice volumes.
///
/// DFSPH has no explicit pressure term. In its density solve every dummy
/// particle carries a density constraint of its own, as a fluid particle
/// that does not move: rho_b = rho_b,walls + sum_f m W_bf (its own set's
/// dummies, fixed, plus the fluid), the predicted error e_b = rho_b + dt
/// sum_f m (v_f - v_b) . grad W_fb - rho0, and the Jacobi impulse s_b =
/// omega alpha_b e_b / dt with alpha_b = rho_b / (m rho0 psi_b max(sum_f
/// |grad W_fb|^2, a flat wall's)), clamped as the fluid's so that its summed
/// pressure stays >= 0 (an expanding dummy gives pressure back, never more
/// than it has). The solve stops on the fluid's mean error alone. The impulse on a fluid particle next to the wall is
/// then the symmetric pair's, rho0 psi_b (s_i / rho_i + s_b / rho_b) grad W_ib. With the single-sided impulse alone
/// (Akinci eq. 10, BoundaryAkinci2012) a fluid particle can only push itself off the wall through its own constraint's
/// gradient, sum_j m grad W_ij + sum_b rho0 psi_b grad W_ib, which vanishes where the dummies complete its support: the
/// first layer closes in on the wall until its support is lopsided (measured in still water: 0.15-0.2 dx from the
/// wall's surface, 16-20 % sparser, docs/validation.md). A pressure that the walls carry themselves is what Adami's
/// condition gives WCSPH; here the constraint gives it to DFSPH, and every pair impulse stays antisymmetric (the dummy
/// takes the reaction). The divergence solve keeps the single-sided wall term. The dummies' pressure is p_b = rho_b
/// times its summed impulses over dt (wallPressures()).
///
/// Left out: Adami's body-acceleration term (g - a_b): bodies extrapolate
/// along g alone, which is right for a body at rest or in uniform motion.
/// A dummy's fixed density counts its own set only (a wall's walls, a
/// body's own particles), not a body's dummies near a wall. Split among
/// processes, a dummy particle averages the fluid its process owns: near a
/// slab border that is a Shepard average over fewer particles (WCSPH);
/// DFSPH with this model is refused there (Simulation).

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "sph/boundary/BoundaryAkinci2012.hpp"
#include "sph/kernels/LatticeSum.hpp"

namespace sph {

class BoundaryAdami2012 : public BoundaryAkinci2012 {
 public:
  /// As BoundaryAkinci2012, with walls and bodies sampled in
  /// FluidParameters::wallLayers() layers (at least 2 for this model).
  BoundaryAdami2012(StaticBoundary walls, DynamicBoundary bodies, const FluidParameters& parameters,
                    const AnyKernelSet& kernels);

  /// The base's wall-law storage, then, for a pressure form with a wall
  /// term, every dummy particle's pressure p_b from the fluid's (x, rho, p).
  template <class Term, class Kernels>
  void beginForces(const Term& term, std::span<const Vec3> x, std::span<const Real> rho, std::span<const Real> p,
                   const Kernels& kernels, Neighborhood& neighbors, const Executor& executor) {
    BoundaryAkinci2012::beginForces(term, x, rho, p, kernels, neighbors, executor);
    if constexpr (Term::kWalls) {
      for (std::size_t set = 0; set < Neighborhood::kSetCount; ++set)
        dummyPressures(set, x, rho, p, kernels, neighbors, executor);
    }
  }

  // --- DFSPH: the dummies' own density constraints (see the header) ------
  static constexpr bool kWallConstraints = true;
  /// Before the step's solves (positions fixed): each dummy's density,
  /// factor alpha_b and the gradients grad W_fb over its fluid neighbours;
  /// no impulse yet.
  template <class Kernels>
  void prepareWallConstraints(std::span<const Vec3> x, Real mass, const Kernels& kernels, Neighborhood& neighbors,
                              const Executor& executor);
  /// Before a density solve of step `dt`, with the fluid's pressure p of the
  /// last step (or the first step's estimate): the dummies start from
  /// `warm` times the Shepard average of it
  /// extrapolated along gravity (the WCSPH wall pressure above), as the
  /// impulse s_b = warm p_b / rho_b dt, already summed (the warm start
  /// applies it with the fluid's).
  template <class Kernels>
  void startWallConstraints(std::span<const Vec3> x, std::span<const Real> rho, std::span<const Real> p, Real warm,
                            Real dt, const Kernels& kernels, Neighborhood& neighbors, const Executor& executor) {
    for (std::size_t set = 0; set < Neighborhood::kSetCount; ++set) {
      Constraints& c = m_constraints[set];
      std::fill(c.impulse.begin(), c.impulse.end(), Real(0));
      std::fill(c.summed.begin(), c.summed.end(), Real(0));
      std::vector<Real>& own = m_ownImpulses[set];
      std::fill(own.begin(), own.end(), Real(0));
      if (!m_constraintLists[set] || warm <= 0) continue;
      dummyPressures(set, x, rho, p, kernels, neighbors, executor);
      const std::vector<Real>& pb = m_ownPressures[set];
      for (std::size_t b = 0; b < c.summed.size(); ++b) {
        c.summed[b] = warm * pb[b] / c.density[b] * dt;
        own[b] = c.summed[b] / c.density[b];
      }
    }
  }
  /// One Jacobi iteration's impulse s_b of every dummy from the fluid's
  /// velocities v (not yet summed; SetView::impulse gives s_b / rho_b).
  void updateWallImpulses(std::span<const Vec3> v, Real mass, Real dt, Real omega, const Executor& executor);
  /// The iteration's impulses are applied: adds them to the dummies' sums.
  void commitWallImpulses();
  /// After the density solve of step `dt`: the dummies' pressures p_b =
  /// rho_b sum s_b / dt (wallPressures()); no impulse left for later solves.
  void finishWallConstraints(Real dt);
  /// The base's reactions of the fluid's impulses, plus those of the
  /// dummies' own, m rho0 psi_b (sum s_b / dt) / rho_b grad W_ib.
  template <class Kernels, class PressureOverDt>
  void addImpulseReactions(std::span<const Vec3> x, std::span<const Real> rho, Real mass, const Kernels& kernels,
                           Neighborhood& neighbors, const Executor& executor, PressureOverDt&& pressureOverDt);

  /// The dummy particles' pressures [Pa] of the last force pass with a wall
  /// term (WCSPH), or of the last density solve (DFSPH); empty before
  /// either: static walls, then bodies.
  std::span<const Real> wallPressures() const { return m_ownPressures[Neighborhood::kWalls]; }
  std::span<const Real> bodyPressures() const { return m_ownPressures[Neighborhood::kBodies]; }

 private:
  /// What a set's dummies carry through DFSPH's density solve.
  struct Constraints {
    std::vector<Real> fixedDensity;  ///< rho0 sum psi W over its own set, normalised; computed once
    std::vector<Real> density;       ///< rho_b of the step
    std::vector<Real> alpha;         ///< alpha_b of the step
    std::vector<Real> impulse;       ///< s_b of the iteration
    std::vector<Real> summed;        ///< sum of s_b (then / dt)
    std::vector<Vec3> gradients;     ///< grad W_fb in the transposed list's order
  };
  /// The fixed part of each dummy's density: its own set's dummies.
  template <class Kernel>
  void fixedDensities(std::size_t set, const Kernel& kernel);

  /// Every dummy of set `set`: p_b, the Shepard average (see the header).
  template <class Kernels>
  void dummyPressures(std::size_t set, std::span<const Vec3> x, std::span<const Real> rho, std::span<const Real> p,
                      const Kernels& kernels, Neighborhood& neighbors, const Executor& executor) {
    const std::span<const Vec3> xb = positionsOf(set);
    std::vector<Real>& out = m_ownPressures[set];
    out.resize(xb.size());
    if (xb.empty()) return;
    const NeighborList& t = neighbors.transposed(set, xb.size());
    const Vec3 g = m_gravity;
    executor.forEach(xb.size(), [&](std::size_t b) {
      Real weighted = 0, weights = 0;
      for (const std::uint32_t i : t.of(b)) {
        const Vec3 rbi = xb[b] - x[i];
        const Real w = kernels.density.value(rbi.norm());
        weighted += (p[i] + rho[i] * g.dot(rbi)) * w;
        weights += w;
      }
      out[b] = weights > 0 ? std::max(Real(0), weighted / weights) : Real(0);
    });
  }

  /// sum |grad W|^2 over the fluid lattice's plane one spacing from a
  /// dummy: a flat wall's first layer, the least coupling alpha_b assumes.
  template <class Gradient>
  Real flatWallCoupling(const Gradient& gradient) const {
    const Real dx = m_spacing;
    return Real(sumOverLatticePlane(gradient, dx, [&](int a, int b) {
      const Vec3 r(Real(a) * dx, Real(b) * dx, dx);
      return double(gradient.gradient(r, r.norm()).squaredNorm());
    }));
  }
  /// The particles of set `set`: the static walls or the bodies.
  std::span<const Vec3> positionsOf(std::size_t set) const {
    return set == Neighborhood::kWalls ? m_walls.positions() : m_bodies.positions();
  }

  Real m_densityNormalisation = 1;  ///< the fluid's summation factor (kernels/LatticeSum.hpp)
  Real m_spacing = 0;               ///< dx [m]
  Real m_flatCoupling = 0;          ///< flatWallCoupling() of the kernels, once
  std::array<Constraints, Neighborhood::kSetCount> m_constraints;
  /// The transposed lists of the step (Neighborhood::transposed), from
  /// prepareWallConstraints to the step's density solve and reactions.
  std::array<const NeighborList*, Neighborhood::kSetCount> m_constraintLists{};
};

template <class Kernel>
void BoundaryAdami2012::fixedDensities(std::size_t set, const Kernel& kernel) {
  std::vector<Real>& fixed = m_constraints[set].fixedDensity;
  const Real radius = kernel.supportRadius();
  const Real scale = m_restDensity * m_densityNormalisation;
  if (set == Neighborhood::kWalls) {
    const auto xb = m_walls.positions();
    const auto psi = m_walls.volumes();
    fixed.assign(xb.size(), Real(0));
    for (std::size_t b = 0; b < xb.size(); ++b) {
      double sum = 0;
      m_walls.grid().forEachCandidate(xb[b], [&](std::uint32_t k) {
        const Real r = (xb[b] - xb[k]).norm();
        if (r < radius) sum += double(psi[k]) * double(kernel.value(r));
      });
      fixed[b] = scale * Real(sum);
    }
    return;
  }
  const auto psi = m_bodies.volumes();
  const auto bodyOf = m_bodies.bodyOfParticle();
  fixed.assign(m_bodies.size(), Real(0));
  for (std::uint32_t body = 0; body < m_bodies.bodyCount(); ++body) {
    const auto local = m_bodies.localPositions(body);
    std::size_t first = 0;
    while (first < bodyOf.size() && bodyOf[first] != body) ++first;
    for (std::size_t a = 0; a < local.size(); ++a) {
      double sum = 0;
      for (std::size_t k = 0; k < local.size(); ++k) {
        const Real r = (local[a] - local[k]).norm();
        if (r < radius) sum += double(psi[first + k]) * double(kernel.value(r));
      }
      fixed[first + a] = scale * Real(sum);
    }
  }
}

template <class Kernels>
void BoundaryAdami2012::prepareWallConstraints(std::span<const Vec3> x, Real mass, const Kernels& kernels,
                                               Neighborhood& neighbors, const Executor& executor) {
  const Views all = views();
  if (m_flatCoupling == Real(0)) m_flatCoupling = flatWallCoupling(kernels.gradient);
  const Real flat = m_flatCoupling;
  for (std::size_t set = 0; set < Neighborhood::kSetCount; ++set) {
    Constraints& c = m_constraints[set];
    const std::size_t count = positionsOf(set).size();
    m_constraintLists[set] = nullptr;
    m_ownImpulses[set].assign(count, Real(0));
    if (count == 0 || !neighbors.boundary(set)) continue;
    if (c.fixedDensity.size() != count) fixedDensities(set, kernels.density);
    const NeighborList& t = neighbors.transposed(set, count);
    m_constraintLists[set] = &t;
    c.density.resize(count);
    c.alpha.resize(count);
    c.impulse.assign(count, Real(0));
    c.summed.assign(count, Real(0));
    c.gradients.resize(t.pairCount());
    const SetView view = all[set];
    const Real m = mass, rho0 = m_restDensity, norm = m_densityNormalisation;
    executor.forEach(count, [&](std::size_t b) {
      Real sum = 0, squares = 0;
      Vec3* gradients = c.gradients.data() + t.offsets[b];
      for (const std::uint32_t i : t.of(b)) {
        const Vec3 rib = x[i] - view.x[b];
        const Real r = rib.norm();
        sum += kernels.density.value(r);
        const Vec3 gradient = kernels.gradient.gradient(rib, r);
        *gradients++ = gradient;
        squares += gradient.squaredNorm();
      }
      const Real rho = c.fixedDensity[b] + norm * m * sum;
      c.density[b] = rho;
      // At least a flat wall's coupling: a dummy with a few fluid particles
      // at the rim of its support would otherwise kick them with a factor
      // that grows without bound as they leave (measured: a still tank's
      // energy guard at 0.08 s).
      const Real denominator = m * rho0 * view.psi[b] * std::max(squares, flat);
      c.alpha[b] = rho / denominator;
    });
  }
}

template <class Kernels, class PressureOverDt>
void BoundaryAdami2012::addImpulseReactions(std::span<const Vec3> x, std::span<const Real> rho, Real mass,
                                            const Kernels& kernels, Neighborhood& neighbors, const Executor& executor,
                                            PressureOverDt&& pressureOverDt) {
  BoundaryAkinci2012::addImpulseReactions(x, rho, mass, kernels, neighbors, executor, pressureOverDt);
  const Views all = views();
  for (std::size_t set = 0; set < Neighborhood::kSetCount; ++set) {
    const NeighborList* t = m_constraintLists[set];
    if (!t) continue;
    if (set == Neighborhood::kWalls && !m_recordWallForces) continue;
    std::vector<Vec3>& out = set == Neighborhood::kWalls ? m_wallForces : m_bodyForces;
    const Constraints& c = m_constraints[set];
    const SetView view = all[set];
    const Real m = mass, rho0 = m_restDensity;
    executor.forEach(out.size(), [&](std::size_t b) {
      if (c.summed[b] == Real(0)) return;
      Vec3 sum = Vec3::Zero();
      for (std::size_t k = t->offsets[b]; k < t->offsets[b + 1]; ++k) sum += c.gradients[k];
      out[b] += (m * rho0 * view.psi[b] * c.summed[b] / c.density[b]) * sum;
    });
  }
}

}  // namespace sph
