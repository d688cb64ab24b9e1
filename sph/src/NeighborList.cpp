#include "sph/NeighborList.hpp"

#include <algorithm>
#include <stdexcept>

namespace sph {

void buildNeighborList(std::span<const Vec3> queries, std::span<const Vec3> points, const UniformGrid& grid,
                       Real radius, bool excludeSelf, const Executor& executor, NeighborList& out) {
  if (radius > grid.cellSize()) throw std::invalid_argument("buildNeighborList: radius exceeds the grid's cell size");
  const Real radius2 = radius * radius;
  const std::size_t n = queries.size();
  out.offsets.resize(n + 1);
  out.offsets[0] = 0;

  // Each thread gathers the lists of a contiguous chunk of queries into its
  // own buffer; the buffers are then concatenated in chunk order.
  const int chunks = executor.threads();
  auto& buffers = out.chunkBuffers;
  buffers.resize(static_cast<std::size_t>(chunks));
  executor.forEachChunk(n, [&](int chunk, std::size_t begin, std::size_t end) {
    // Work on a vector whose header lives on this thread's stack: the headers
    // in `buffers` share cache lines, and updating them on every push_back
    // from two threads made the search slower on two threads than on one.
    std::vector<std::uint32_t> buffer;
    buffer.swap(buffers[static_cast<std::size_t>(chunk)]);
    buffer.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 xi = queries[i];
      grid.forEachCandidate(xi, [&](std::uint32_t j) {
        if (excludeSelf && j == i) return;
        if (withinRadius(xi, points[j], radius2)) buffer.push_back(j);
      });
      out.offsets[i + 1] = static_cast<std::uint32_t>(buffer.size());  // local count, fixed below
    }
    buffer.swap(buffers[static_cast<std::size_t>(chunk)]);
  });
  std::vector<std::size_t> chunkBase(static_cast<std::size_t>(chunks) + 1, 0);
  for (int c = 0; c < chunks; ++c) chunkBase[c + 1] = chunkBase[c] + buffers[c].size();
  if (chunkBase.back() > 0xffffffffull) throw std::runtime_error("buildNeighborList: too many pairs");
  out.indices.resize(chunkBase.back());
  executor.forEachChunk(n, [&](int chunk, std::size_t begin, std::size_t end) {
    const auto base = static_cast<std::uint32_t>(chunkBase[static_cast<std::size_t>(chunk)]);
    for (std::size_t i = begin; i < end; ++i) out.offsets[i + 1] += base;
    std::copy(buffers[chunk].begin(), buffers[chunk].end(), out.indices.begin() + base);
  });
}

}  // namespace sph
