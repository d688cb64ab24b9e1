#include "sph/ZOrder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>

namespace sph {

namespace {
std::uint64_t spreadBits(std::uint32_t v) {
  std::uint64_t x = v & 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}
}  // namespace

std::uint64_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spreadBits(x) | (spreadBits(y) << 1) | (spreadBits(z) << 2);
}

std::vector<std::uint32_t> zOrderPermutation(std::span<const Vec3> positions, Real cellSize) {
  const std::size_t n = positions.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return order;
  Vec3 lower = positions[0];
  for (const auto& p : positions) lower = lower.cwiseMin(p);
  const Real inv = Real(1) / cellSize;
  std::vector<std::uint64_t> keys(n);
  std::uint64_t used = 0;  // every bit set in some key
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<std::uint32_t>(std::clamp((positions[i][a] - lower[a]) * inv, Real(0), Real(0x1fffff)));
    keys[i] = mortonCode(c[0], c[1], c[2]);
    used |= keys[i];
  }
  // Stable LSD radix sort of (key, index) by bytes, over the bytes that some
  // key uses (two for a tank of 40 cells across): the same permutation as a
  // stable comparison sort, in linear time.
  const int bytes = (std::bit_width(used) + 7) / 8;
  std::vector<std::uint64_t> keysOut(n);
  std::vector<std::uint32_t> orderOut(n);
  for (int byte = 0; byte < bytes; ++byte) {
    const int shift = 8 * byte;
    std::array<std::size_t, 257> start{};
    for (std::size_t k = 0; k < n; ++k) ++start[((keys[k] >> shift) & 0xff) + 1];
    for (int d = 0; d < 256; ++d) start[d + 1] += start[d];
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t to = start[(keys[k] >> shift) & 0xff]++;
      keysOut[to] = keys[k];
      orderOut[to] = order[k];
    }
    keys.swap(keysOut);
    order.swap(orderOut);
  }
  return order;
}

}  // namespace sph
