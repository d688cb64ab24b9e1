#include "sph/NeighborList.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(SPH_REAL_DOUBLE)
#include <immintrin.h>
#define SPH_HAVE_AVX512_GATHER 1  // and AVX2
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

/// Lane indices of the set bits of each 8-bit mask, in order: the
/// permutation that packs the kept lanes of an AVX2 register to its front.
struct PackTable {
  alignas(32) std::uint32_t lanes[256][8];
  PackTable() {
    for (int mask = 0; mask < 256; ++mask) {
      int n = 0;
      for (int lane = 0; lane < 8; ++lane)
        if (mask & (1 << lane)) lanes[mask][n++] = static_cast<std::uint32_t>(lane);
      while (n < 8) lanes[mask][n++] = 0;
    }
  }
};

/// 8 candidates at a time: distances, mask, pack by a table permutation.
__attribute__((target("avx2,popcnt"))) std::size_t gatherAvx2(std::span<const Vec3> queries, const UniformGrid& grid,
                                                              Real radius, std::uint32_t selfMask, std::size_t begin,
                                                              std::size_t end, IndexBuffer& storage,
                                                              std::uint32_t* offsets) {
  static_assert(std::is_same_v<Real, float>);
  static const PackTable table;
  const __m256 radius2 = _mm256_set1_ps(radius * radius);
  const __m256i laneIndex = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const UniformGrid::Sorted points = grid.sorted();
  std::size_t count = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = queries[i];
    const __m256i self = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(i) | selfMask));
    const __m256 qx = _mm256_set1_ps(xi.x()), qy = _mm256_set1_ps(xi.y()), qz = _mm256_set1_ps(xi.z());
    const Runs runs = candidateRuns(grid, xi, radius);
    std::uint32_t* out = reserve(storage, count, runs.candidates);
    for (int r = 0; r < runs.count; ++r) {
      for (std::uint32_t k = runs.begin[r]; k < runs.end[r]; k += 8) {
        const auto remaining = static_cast<int>(std::min<std::uint32_t>(runs.end[r] - k, 8));
        const __m256i lanes = _mm256_cmpgt_epi32(_mm256_set1_epi32(remaining), laneIndex);
        const __m256 dx = _mm256_sub_ps(qx, _mm256_maskload_ps(points.x + k, lanes));
        const __m256 dy = _mm256_sub_ps(qy, _mm256_maskload_ps(points.y + k, lanes));
        const __m256 dz = _mm256_sub_ps(qz, _mm256_maskload_ps(points.z + k, lanes));
        const __m256 d2 =
            _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_add_ps(_mm256_mul_ps(dy, dy), _mm256_mul_ps(dz, dz)));
        const __m256i j = _mm256_maskload_epi32(reinterpret_cast<const int*>(points.index + k), lanes);
        const __m256i within = _mm256_and_si256(_mm256_castps_si256(_mm256_cmp_ps(d2, radius2, _CMP_LT_OQ)), lanes);
        const __m256i keep = _mm256_andnot_si256(_mm256_cmpeq_epi32(j, self), within);
        const int mask = _mm256_movemask_ps(_mm256_castsi256_ps(keep));
        const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(table.lanes[mask]));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + count), _mm256_permutevar8x32_epi32(j, order));
        count += static_cast<std::size_t>(_mm_popcnt_u32(static_cast<unsigned>(mask)));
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
bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  return has;
}
#endif

enum class Kernel { Scalar, Avx2, Avx512 };

Kernel chooseKernel(NeighborGather gather) {
#ifdef SPH_HAVE_AVX512_GATHER
  const bool avx512 = cpuHasAvx512(), avx2 = cpuHasAvx2();
  switch (gather) {
    case NeighborGather::Fastest:
      return avx512 ? Kernel::Avx512 : (avx2 ? Kernel::Avx2 : Kernel::Scalar);
    case NeighborGather::Avx512:
      return avx512 ? Kernel::Avx512 : Kernel::Scalar;
    case NeighborGather::Avx2:
      return avx2 ? Kernel::Avx2 : Kernel::Scalar;
    case NeighborGather::Scalar:
      break;
  }
#else
  (void)gather;
#endif
  return Kernel::Scalar;
}

/// Puts the chunks' lists behind each other in out.indices (chunk 0 is
/// already there, the others are in out.chunkBuffers) and shifts each
/// chunk's offsets by the pairs before it.
void mergeChunks(const std::vector<std::size_t>& chunkCount, std::size_t n, const Executor& executor,
                 NeighborList& out) {
  const int chunks = executor.threads();
  const auto& buffers = out.chunkBuffers;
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
    const std::size_t to =
        chunkBase[1] + toCopy * static_cast<std::size_t>(chunk + 1) / static_cast<std::size_t>(chunks);
    for (int c = 1; c < chunks && from < to; ++c) {
      const std::size_t lo = std::max(from, chunkBase[c]), hi = std::min(to, chunkBase[c + 1]);
      if (lo >= hi) continue;
      std::memcpy(out.indices.data() + lo, buffers[c].data() + (lo - chunkBase[c]), (hi - lo) * sizeof(std::uint32_t));
      from = hi;
    }
  });
}

}  // namespace

bool neighborGatherAvailable(NeighborGather gather) {
  switch (gather) {
    case NeighborGather::Avx512:
      return chooseKernel(gather) == Kernel::Avx512;
    case NeighborGather::Avx2:
      return chooseKernel(gather) == Kernel::Avx2;
    default:
      return true;
  }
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
  const Kernel kernel = chooseKernel(gather);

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
    switch (kernel) {
#ifdef SPH_HAVE_AVX512_GATHER
      case Kernel::Avx512:
        count = gatherAvx512(queries, grid, radius, selfMask, begin, end, storage, out.offsets.data());
        break;
      case Kernel::Avx2:
        count = gatherAvx2(queries, grid, radius, selfMask, begin, end, storage, out.offsets.data());
        break;
#endif
      default:
        count = gatherScalar(queries, grid, radius, selfMask, begin, end, storage, out.offsets.data());
    }
    chunkCount[static_cast<std::size_t>(chunk)] = count;
    storage.swap(home);
  });
  mergeChunks(chunkCount, n, executor, out);
}

}  // namespace sph
