#pragma once
/// Z-order (Morton) reordering: particles close in space end up close in
/// memory, so a neighbour loop touches few cache lines.

#include <cstdint>
#include <span>
#include <vector>

#include "sph/Real.hpp"

namespace sph {

/// Interleaves the low 21 bits of x, y, z (x in bit 0).
std::uint64_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z);

/// Permutation newToOld that sorts `positions` by the Morton code of their
/// cell of edge `cellSize`; ties keep their order (stable). A radix sort over
/// the code's used bytes.
std::vector<std::uint32_t> zOrderPermutation(std::span<const Vec3> positions, Real cellSize);

}  // namespace sph
