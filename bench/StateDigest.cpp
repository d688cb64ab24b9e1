// Prints a digest of a fixed short run: the positions, velocities and
// densities of every fluid particle in id order, hashed bit for bit. Two
// builds that print the same digest computed the same results.
//
//   sph_state_digest <tank|dam-break|floating-box> <steps> <threads>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "DamBreak.hpp"
#include "FloatingBox.hpp"
#include "HydrostaticTank.hpp"

namespace {

using namespace sph;

struct Digest {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ p[k]) * 1099511628211ull;
  }
};

std::uint64_t digestOf(const Simulation& sim) {
  const auto ids = sim.fluid().ids();
  std::vector<std::size_t> byId(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) byId[ids[k] % ids.size()] = k;  // ids are 0..n-1 without spills
  Digest d;
  for (const std::size_t k : byId) {
    d.add(ids.data() + k, sizeof(ids[k]));
    d.add(sim.positions()[k].data(), sizeof(Vec3));
    d.add(sim.velocities()[k].data(), sizeof(Vec3));
    d.add(sim.densities().data() + k, sizeof(Real));
  }
  return d.hash;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <tank|dam-break|floating-box> <steps> <threads>\n", argv[0]);
    return 2;
  }
  const std::string scene = argv[1];
  const int steps = std::stoi(argv[2]);
  const int threads = std::stoi(argv[3]);
  std::optional<GuardViolation> failure;
  auto report = [&](const Simulation& sim) {
    std::printf("%s steps=%llu particles=%zu time=%.9g digest=%016llx%s\n", scene.c_str(),
                static_cast<unsigned long long>(sim.stepCount()), sim.fluidCount(), sim.time(),
                static_cast<unsigned long long>(digestOf(sim)), failure ? " (stopped by the guard)" : "");
  };
  if (scene == "tank") {
    scenes::HydrostaticTankDef def = scenes::defaultHydrostaticTankDef();
    def.threads = threads;
    auto tank = scenes::buildHydrostaticTank(def);
    for (int s = 0; s < steps && !failure; ++s) failure = tank.simulation.step();
    report(tank.simulation);
  } else if (scene == "dam-break") {
    scenes::DamBreakDef def;
    def.threads = threads;
    auto dam = scenes::buildDamBreak(def);
    for (int s = 0; s < steps && !failure; ++s) failure = dam.simulation.step();
    report(dam.simulation);
  } else if (scene == "floating-box") {
    scenes::FloatingBoxDef def;
    def.particleSpacing = Real(0.04);
    def.threads = threads;
    auto box = scenes::buildFloatingBox(def);
    for (int s = 0; s < steps && !failure; ++s) failure = box->coupling->step();
    report(*box->simulation);
  } else {
    std::fprintf(stderr, "unknown scene '%s'\n", scene.c_str());
    return 2;
  }
  return failure ? 3 : 0;
}
