#include "MemoryEstimate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sph::scenes {

namespace {

// Peak resident bytes per particle, measured with GNU time's maximum
// resident set over --max-steps 2 with a frame written: 410 B per fluid
// particle (floating-box, 4.0 M fluid and 0.22 M boundary particles:
// 1.68 GB; dam-break-on-obstacle, 0.45 M and 0.09 M: 209 MB), rounded up.
constexpr double kBytesPerFluidParticle = 450;
constexpr double kBytesPerBoundaryParticle = 150;
constexpr double kBaseBytes = 64.0 * 1024 * 1024;  // the process before any particle (22 MB measured)

}  // namespace

double estimatedRunBytes(std::size_t fluid, std::size_t boundary) {
  return kBaseBytes + kBytesPerFluidParticle * double(fluid) + kBytesPerBoundaryParticle * double(boundary);
}

std::optional<double> availableMemoryBytes() {
  std::optional<double> available;
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double kib = 0;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") {
      available = kib * 1024;
      break;
    }
  rlimit limit{};  // ulimit -v caps it too
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    available = std::min(available.value_or(double(limit.rlim_cur)), double(limit.rlim_cur));
  return available;
}

void requireMemoryFor(std::size_t fluid, std::size_t boundary) {
  const std::optional<double> available = availableMemoryBytes();
  const double need = estimatedRunBytes(fluid, boundary);
  if (!available || need <= *available) return;
  constexpr double kGiB = 1024.0 * 1024 * 1024;
  char message[256];
  std::snprintf(message, sizeof message,
                "--dx: %zu fluid and %zu boundary particles need about %.1f GiB, more than the %.1f GiB this "
                "process may use (MemAvailable, ulimit -v); use a coarser --dx",
                fluid, boundary, need / kGiB, *available / kGiB);
  throw std::invalid_argument(message);
}

}  // namespace sph::scenes
