#pragma once
/// A 64-bit digest of a simulation's state, to check that two builds (or
/// two thread counts) computed the same results bit for bit.
///
/// FNV-1a over, in this order: the clock (time, step count, spilled count);
/// every fluid particle in id order (id, position, velocity, density,
/// pressure); every body (centre, orientation, the fluid's force and
/// torque). Callers may add more (the probe rows) with add().

#include <cstddef>
#include <cstdint>

namespace sph {

class Simulation;

class StateDigest {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) m_hash = (m_hash ^ p[k]) * 1099511628211ull;
  }
  template <class T>
  void addValue(const T& value) {
    add(&value, sizeof(T));
  }
  std::uint64_t value() const { return m_hash; }

 private:
  std::uint64_t m_hash = 1469598103934665603ull;
};

/// The digest of `simulation`'s clock, fluid and bodies (see above).
StateDigest digestOf(const Simulation& simulation);

}  // namespace sph
