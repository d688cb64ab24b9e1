#pragma once
/// Wall time spent in each phase of the step, filled by scoped timers.

#include <array>
#include <chrono>
#include <string_view>

namespace sph {

enum class Phase { NeighborSearch, Density, Pressure, Forces, TimeStep, Integration, BoundaryForces, Guard, Count };

inline constexpr std::array<std::string_view, static_cast<std::size_t>(Phase::Count)> kPhaseNames = {
    "neighbor_search", "density", "pressure", "forces", "time_step", "integration", "boundary_forces", "guard"};

struct PhaseProfile {
  std::array<double, static_cast<std::size_t>(Phase::Count)> seconds{};
  double& operator[](Phase phase) { return seconds[static_cast<std::size_t>(phase)]; }
  double operator[](Phase phase) const { return seconds[static_cast<std::size_t>(phase)]; }
  double total() const {
    double sum = 0;
    for (double s : seconds) sum += s;
    return sum;
  }
};

/// Adds the time between construction and destruction to profile[phase].
class ScopedPhaseTimer {
 public:
  ScopedPhaseTimer(PhaseProfile& profile, Phase phase)
      : m_target(profile[phase]), m_start(std::chrono::steady_clock::now()) {}
  ~ScopedPhaseTimer() { m_target += std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }
  ScopedPhaseTimer(const ScopedPhaseTimer&) = delete;
  ScopedPhaseTimer& operator=(const ScopedPhaseTimer&) = delete;

 private:
  double& m_target;
  std::chrono::steady_clock::time_point m_start;
};

}  // namespace sph
