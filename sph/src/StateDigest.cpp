#include "sph/StateDigest.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "sph/Simulation.hpp"

namespace sph {

StateDigest digestOf(const Simulation& simulation) {
  StateDigest d;
  d.addValue(simulation.time());
  d.addValue(simulation.stepCount());
  d.addValue(static_cast<std::uint64_t>(simulation.spilledCount()));
  const auto ids = simulation.fluid().ids();
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  const auto x = simulation.positions();
  const auto v = simulation.velocities();
  const auto rho = simulation.densities();
  const auto p = simulation.pressures();
  for (const std::size_t k : order) {
    d.addValue(ids[k]);
    d.add(x[k].data(), sizeof(Vec3));
    d.add(v[k].data(), sizeof(Vec3));
    d.addValue(rho[k]);
    d.addValue(p[k]);
  }
  const DynamicBoundary& bodies = simulation.bodies();
  for (std::uint32_t b = 0; b < bodies.bodyCount(); ++b) {
    d.add(bodies.centre(b).data(), sizeof(Vec3));
    d.add(bodies.orientation(b).coeffs().data(), 4 * sizeof(Real));
    d.add(bodies.force(b).data(), sizeof(Vec3));
    d.add(bodies.torque(b).data(), sizeof(Vec3));
  }
  return d;
}

}  // namespace sph
