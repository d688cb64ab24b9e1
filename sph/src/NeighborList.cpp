#include "sph/NeighborList.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(SPH_REAL_DOUBLE)
#include <immintrin.h>
#define SPH_HAVE_AVX512_GATHER 1
#endif

namespace sph {

namespace {

/// The rows of candidates of one query (at most 9).
struct Runs {
  std::uint32_t begin[9];
  std::uint32_t end[9];
  int count = 0;
  std::size_t candidates = 0;
};

inline Runs candidateRuns(const UniformGrid& grid, const Vec3& x, Real radius) {
  Runs runs;
  grid.forEachCandidateRun(x, radius, [&](std::uint32_t begin, std::uint32_t end) {
    runs.begin[runs.count] = begin;
    runs.end[runs.count] = end;
    ++runs.count;
    runs.candidates += end - begin;
  });
  return runs;
}

/// Room for the candidates of one query, plus one SIMD register of slack.
constexpr std::size_t kSlack = 16;

inline std::uint32_t* reserve(IndexBuffer& storage, std::size_t count, std::size_t needed) {
  if (count + needed + kSlack > storage.size())
    storage.resize(std::max<std::size_t>(2 * storage.size(), count + needed + kSlack + 4096));
  return storage.data();
}

// Both kernels below gather the lists of queries [begin, end) into `storage`
// from index 0 (its size is only room to write here), write the running
// count after each query to offsets[i + 1] and return the total. They test
// the same candidates in the same order with the same arithmetic as
// withinRadius(), so they give identical lists.

std::size_t gatherScalar(std::span<const Vec3> queries, const UniformGrid& grid, Real radius, std::uint32_t selfMask,
                         std::size_t begin, std::size_t end, IndexBuffer& storage, std::uint32_t* offsets) {
  const Real radius2 = radius * radius;
  const UniformGrid::Sorted points = grid.sorted();
  std::size_t count = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = queries[i];
    // No point has index UINT32_MAX (the grid holds fewer points).
    const std::uint32_t self = static_cast<std::uint32_t>(i) | selfMask;
    const Runs runs = candidateRuns(grid, xi, radius);
    std::uint32_t* out = reserve(storage, count, runs.candidates);
    for (int r = 0; r < runs.count; ++r) {
      // Branch-free: every candidate is written, and kept by advancing the
      // count; about one candidate in five is a neighbour, too few and too
      // irregular for a branch to predict.
      for (std::uint32_t k = runs.begin[r]; k < runs.end[r]; ++k) {
        const std::uint32_t j = points.index[k];
        out[count] = j;
        count += static_cast<std::size_t>(withinRadius(xi, Vec3(points.x[k], points.y[k], points.z[k]), radius2) &
                                          (j != self));
      }
    }
    offsets[i + 1] = static_cast<std::uint32_t>(count);  // local count, fixed by the caller
  }
  return count;
}

#ifdef SPH_HAVE_AVX512_GATHER
/// 16 candidates at a time: distances, mask, compress. The compressed
/// register is stored whole (kSlack), which is much faster than a masked
/// compress-store on AMD Zen 4.
__attribute__((target("avx512f,popcnt"))) std::size_t gatherAvx512(std::span<const Vec3> queries,
                                                                   const UniformGrid& grid, Real radius,
                                                                   std::uint32_t selfMask, std::size_t begin,
                                                                   std::size_t end, IndexBuffer& storage,
                                                                   std::uint32_t* offsets) {
  static_assert(std::is_same_v<Real, float>);
  const __m512 radius2 = _mm512_set1_ps(radius * radius);
  const UniformGrid::Sorted points = grid.sorted();
  std::size_t count = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = queries[i];
    const __m512i self = _mm512_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(i) | selfMask));
    const __m512 qx = _mm512_set1_ps(xi.x()), qy = _mm512_set1_ps(xi.y()), qz = _mm512_set1_ps(xi.z());
    const Runs runs = candidateRuns(grid, xi, radius);
    std::uint32_t* out = reserve(storage, count, runs.candidates);
    for (int r = 0; r < runs.count; ++r) {
      for (std::uint32_t k = runs.begin[r]; k < runs.end[r]; k += 16) {
        const std::uint32_t remaining = runs.end[r] - k;
        const __mmask16 lanes = remaining >= 16 ? __mmask16(0xffff) : __mmask16((1u << remaining) - 1u);
        const __m512 dx = _mm512_sub_ps(qx, _mm512_maskz_loadu_ps(lanes, points.x + k));
        const __m512 dy = _mm512_sub_ps(qy, _mm512_maskz_loadu_ps(lanes, points.y + k));
        const __m512 dz = _mm512_sub_ps(qz, _mm512_maskz_loadu_ps(lanes, points.z + k));
        // Eigen's squaredNorm() of a Vec3 sums x^2 + (y^2 + z^2); so does this.
        const __m512 d2 =
            _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_add_ps(_mm512_mul_ps(dy, dy), _mm512_mul_ps(dz, dz)));
        const __m512i j = _mm512_maskz_loadu_epi32(lanes, points.index + k);
        const __mmask16 keep =
            _mm512_mask_cmpneq_epi32_mask(_mm512_mask_cmp_ps_mask(lanes, d2, radius2, _CMP_LT_OQ), j, self);
        _mm512_storeu_si512(out + count, _mm512_maskz_compress_epi32(keep, j));
        count += static_cast<std::size_t>(_mm_popcnt_u32(keep));
      }
    }
    offsets[i + 1] = static_cast<std::uint32_t>(count);
  }
  return count;
}

bool cpuHasAvx512() {
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt");
  return has;
}
#endif

}  // namespace

bool neighborGatherHasSimd() {
#ifdef SPH_HAVE_AVX512_GATHER
  return std::is_same_v<Real, float> && cpuHasAvx512();
#else
  return false;
#endif
}

void buildNeighborList(std::span<const Vec3> queries, std::span<const Vec3> points, const UniformGrid& grid,
                       Real radius, bool excludeSelf, const Executor& executor, NeighborList& out,
                       NeighborGather gather) {
  if (radius > grid.cellSize()) throw std::invalid_argument("buildNeighborList: radius exceeds the grid's cell size");
  if (points.size() != grid.pointCount())
    throw std::invalid_argument("buildNeighborList: the grid was not built over these points");
  const std::size_t n = queries.size();
  out.offsets.resize(n + 1);
  out.offsets[0] = 0;
  const std::uint32_t selfMask = excludeSelf ? 0u : std::numeric_limits<std::uint32_t>::max();
  const bool simd = gather == NeighborGather::Fastest && neighborGatherHasSimd();

  // Each thread gathers the lists of a contiguous chunk of queries into its
  // own storage: chunk 0 straight into out.indices (no copy on one thread),
  // the others into buffers kept between builds, copied behind it in chunk
  // order afterwards.
  const int chunks = executor.threads();
  auto& buffers = out.chunkBuffers;
  buffers.resize(static_cast<std::size_t>(chunks));
  std::vector<std::size_t> chunkCount(static_cast<std::size_t>(chunks), 0);
  executor.forEachChunk(n, [&](int chunk, std::size_t begin, std::size_t end) {
    // Work on a vector whose header lives on this thread's stack: the headers
    // in `buffers` share cache lines, and updating them from two threads made
    // the search slower on two threads than on one.
    IndexBuffer storage;
    auto& home = chunk == 0 ? out.indices : buffers[static_cast<std::size_t>(chunk)];
    storage.swap(home);
    storage.resize(storage.capacity());  // uninitialized: no cost
    std::size_t count = 0;
#ifdef SPH_HAVE_AVX512_GATHER
    if (simd)
      count = gatherAvx512(queries, grid, radius, selfMask, begin, end, storage, out.offsets.data());
    else
#endif
      count = gatherScalar(queries, grid, radius, selfMask, begin, end, storage, out.offsets.data());
    chunkCount[static_cast<std::size_t>(chunk)] = count;
    storage.swap(home);
  });
  std::vector<std::size_t> chunkBase(static_cast<std::size_t>(chunks) + 1, 0);
  for (int c = 0; c < chunks; ++c) chunkBase[c + 1] = chunkBase[c] + chunkCount[c];
  if (chunkBase.back() > 0xffffffffull) throw std::runtime_error("buildNeighborList: too many pairs");
  out.indices.resize(chunkBase.back());
  if (chunks == 1) return;
  // Every thread copies an equal share of what lies in the buffers (chunks
  // 1.., at out.indices[chunkBase[1] ..]), and fixes its own chunk's offsets.
  const std::size_t toCopy = chunkBase.back() - chunkBase[1];
  executor.forEachChunk(n, [&](int chunk, std::size_t begin, std::size_t end) {
    const auto base = static_cast<std::uint32_t>(chunkBase[static_cast<std::size_t>(chunk)]);
    if (chunk > 0)
      for (std::size_t i = begin; i < end; ++i) out.offsets[i + 1] += base;
    std::size_t from = chunkBase[1] + toCopy * static_cast<std::size_t>(chunk) / static_cast<std::size_t>(chunks);
    const std::size_t to = chunkBase[1] + toCopy * static_cast<std::size_t>(chunk + 1) / static_cast<std::size_t>(chunks);
    for (int c = 1; c < chunks && from < to; ++c) {
      const std::size_t lo = std::max(from, chunkBase[c]), hi = std::min(to, chunkBase[c + 1]);
      if (lo >= hi) continue;
      std::memcpy(out.indices.data() + lo, buffers[c].data() + (lo - chunkBase[c]), (hi - lo) * sizeof(std::uint32_t));
      from = hi;
    }
  });
}

}  // namespace sph
