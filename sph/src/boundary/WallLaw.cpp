#include "sph/boundary/WallLaw.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
/// The bracket of Spalding's law beyond the linear term, and its derivative.
struct Tail {
  double value, derivative;
};
Tail spaldingTail(double uPlus, const WallLawConstants& c) {
  const double k = c.kappa * uPlus;
  const double scale = std::exp(-c.kappa * c.b);
  // e^k - 1 - k - k^2/2 - k^3/6 loses every digit to cancellation for small
  // k: the series from k^4/24 on instead.
  if (k < 0.1) {
    const double value = k * k * k * k / 24 * (1 + k / 5 * (1 + k / 6 * (1 + k / 7)));
    const double derivative = c.kappa * k * k * k / 6 * (1 + k / 4 * (1 + k / 5 * (1 + k / 6)));
    return {scale * value, scale * derivative};
  }
  const double e = std::exp(k);
  return {scale * (e - 1 - k - k * k / 2 - k * k * k / 6), scale * c.kappa * (e - 1 - k - k * k / 2)};
}
}  // namespace

double spaldingYPlus(double uPlus, const WallLawConstants& constants) {
  return uPlus + spaldingTail(uPlus, constants).value;
}

double frictionVelocity(double speed, double distance, double nu, const WallLawConstants& constants) {
  const double reynolds = speed * distance / nu;  // u y / nu = u+ y+
  if (!(reynolds > 0)) return 0;
  // Root of F(u+) = y+(u+) - Re / u+, which rises monotonically from -inf
  // at 0 to >= 0 at sqrt(Re) (y+ >= u+). Start from the sublayer's u+ =
  // sqrt(Re), or in the log layer (Re > 130, y+ > ~11) from a few fixed-point
  // steps of u+ = ln(E Re / u+) / kappa, E = e^{kappa B}: Newton then needs
  // 2 - 4 steps; bisection guards the bracket.
  // Above Re = 1 the log law bounds the root too: at u+ = B + (ln Re + 5) / kappa
  // Spalding's y+ exceeds e^5 Re, so F > 0 there; this keeps e^{kappa u+}
  // far from overflow for any Re.
  double low = 0, high = std::sqrt(reynolds);
  if (reynolds > 1) high = std::min(high, constants.b + (std::log(reynolds) + 5) / constants.kappa);
  double uPlus = high;
  if (reynolds > 130) {
    const double e = std::exp(constants.kappa * constants.b);
    uPlus = 20;
    for (int step = 0; step < 4; ++step) uPlus = std::log(e * reynolds / uPlus) / constants.kappa;
    uPlus = std::clamp(uPlus, 1e-3 * high, high);
  }
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Tail tail = spaldingTail(uPlus, constants);
    const double f = uPlus + tail.value - reynolds / uPlus;
    if (f == 0) break;
    if (f > 0)
      high = uPlus;
    else
      low = uPlus;
    const double step = f / (1 + tail.derivative + reynolds / (uPlus * uPlus));
    if (std::abs(step) <= 1e-12 * uPlus) {
      uPlus -= step;
      break;
    }
    const double next = uPlus - step;
    uPlus = next > low && next < high ? next : 0.5 * (low + high);  // bisect where Newton leaves the bracket
  }
  return speed / uPlus;
}

namespace {
constexpr double kLogReMin = -4.605170185988091;  // ln 1e-2
constexpr double kLogReMax = 18.420680743952367;  // ln 1e8
constexpr double kNodesPerUnit = 128;
}  // namespace

WallShearTable::WallShearTable(double distance, double nu, const WallLawConstants& constants)
    : m_distance(distance), m_nu(nu), m_constants(constants) {
  const int nodes = static_cast<int>(std::ceil((kLogReMax - kLogReMin) * kNodesPerUnit)) + 1;
  m_logUPlus.resize(static_cast<std::size_t>(nodes));
  for (int k = 0; k < nodes; ++k) {
    const double reynolds = std::exp(kLogReMin + k / kNodesPerUnit);
    const double speed = reynolds * nu / distance;
    m_logUPlus[static_cast<std::size_t>(k)] = std::log(speed / frictionVelocity(speed, distance, nu, constants));
  }
}

double WallShearTable::stressPerSpeed(double speed) const {
  const double reynolds = speed * m_distance / m_nu;
  if (!(reynolds > 0)) return 0;
  const double position = (std::log(reynolds) - kLogReMin) * kNodesPerUnit;
  if (position < 0) return m_nu / m_distance;  // sublayer: u+ = y+, tau / rho = nu u / y
  const auto k = static_cast<std::size_t>(position);
  if (k + 1 >= m_logUPlus.size()) {
    const double uTau = frictionVelocity(speed, m_distance, m_nu, m_constants);
    return uTau * uTau / speed;
  }
  const double w = position - double(k);
  const double logUPlus = (1 - w) * m_logUPlus[k] + w * m_logUPlus[k + 1];
  return speed * std::exp(-2 * logUPlus);  // u / u+^2
}

}  // namespace sph
