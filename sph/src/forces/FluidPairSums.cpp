#include "forces/FluidPairSums.hpp"

#include <algorithm>
#include <limits>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(SPH_REAL_DOUBLE)
#include <immintrin.h>
#define SPH_HAVE_AVX512_PAIR_SUMS 1
// GCC 12's _mm512_unpack{lo,hi}_ps pass _mm512_undefined_ps() as the
// pass-through operand of an unmasked builtin, which -Wuninitialized flags.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace sph::detail {

#ifdef SPH_HAVE_AVX512_PAIR_SUMS

namespace {

static_assert(std::is_same_v<Real, float>);
static_assert(sizeof(Vec3) == 3 * sizeof(float), "the gathers read positions as packed float triples");

bool cpuHasAvx512() {
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return has;
}

#define SPH_AVX512 __attribute__((target("avx512f,avx512vl")))

/// One block of up to 16 particles (lane k holds particle begin + k), its
/// neighbour lists transposed a stretch at a time: the stretch's entry t of
/// lane k is j[t * 16 + k], the particle itself where lane k's list has no
/// entry t (always a valid index; masked out of every sum).
struct Block {
  static constexpr std::uint32_t kStretch = 64;
  const std::uint32_t* indices;  // pairs.indices
  std::uint32_t first[16];       // each lane's first entry in `indices`
  std::uint32_t length[16];      // each lane's list length (0 for an empty lane)
  __m512i count;                 // the same as a vector
  __mmask16 lanes;               // lanes that hold a particle
  std::uint32_t longest;         // the longest list of the block
  std::size_t begin;
  alignas(64) std::uint32_t j[kStretch * 16];

  /// Fills j[] with entries [from, from + kStretch) of each lane's list;
  /// returns how many of them any lane has.
  std::uint32_t transpose(std::uint32_t from) {
    const std::uint32_t steps = std::min(kStretch, longest - from);
    for (std::uint32_t k = 0; k < 16; ++k) {
      const auto self = static_cast<std::uint32_t>(begin + (k < end ? k : 0));
      const std::uint32_t* list = indices + first[k];
      const std::uint32_t have = length[k] > from ? std::min(steps, length[k] - from) : 0;
      std::uint32_t t = 0;
      for (; t < have; ++t) j[t * 16 + k] = list[from + t];
      for (; t < steps; ++t) j[t * 16 + k] = self;
    }
    return steps;
  }
  std::uint32_t end;  // lanes in use
};

SPH_AVX512 inline void startBlock(const NeighborList& pairs, std::size_t begin, std::size_t end, Block& b) {
  b.end = static_cast<std::uint32_t>(end - begin);
  b.begin = begin;
  b.lanes = b.end >= 16 ? __mmask16(0xffff) : __mmask16((1u << b.end) - 1u);
  b.indices = pairs.indices.data();
  b.longest = 0;
  for (std::uint32_t k = 0; k < 16; ++k) {
    const std::size_t i = begin + k;
    b.first[k] = k < b.end ? pairs.offsets[i] : 0;
    b.length[k] = k < b.end ? pairs.offsets[i + 1] - pairs.offsets[i] : 0;
    b.longest = std::max(b.longest, b.length[k]);
  }
  b.count = _mm512_loadu_si512(b.length);
}

/// Lanes whose lists have an entry `step`.
SPH_AVX512 inline __mmask16 activeAt(const Block& b, std::uint32_t step) {
  return _mm512_mask_cmpgt_epu32_mask(b.lanes, b.count, _mm512_set1_epi32(static_cast<int>(step)));
}

struct Triples {
  __m512 x, y, z;
};

/// v[j[k]] for the 16 lanes, by 16 three-float loads and a transpose (a
/// 16-lane gather is about five times slower on the machines this was
/// measured on). Lane 4 L + m travels in 128-bit slot L of row m, so that
/// the in-slot 4 x 4 transpose leaves x_0 .. x_15 in order.
SPH_AVX512 inline Triples loadTriples(const Vec3* v, const std::uint32_t* j) {
  const auto* base = reinterpret_cast<const float*>(v);
  __m512 row[4];
  for (int m = 0; m < 4; ++m) {
    __m512 r = _mm512_castps128_ps512(_mm_maskz_loadu_ps(0x7, base + 3 * std::size_t(j[m])));
    r = _mm512_insertf32x4(r, _mm_maskz_loadu_ps(0x7, base + 3 * std::size_t(j[4 + m])), 1);
    r = _mm512_insertf32x4(r, _mm_maskz_loadu_ps(0x7, base + 3 * std::size_t(j[8 + m])), 2);
    r = _mm512_insertf32x4(r, _mm_maskz_loadu_ps(0x7, base + 3 * std::size_t(j[12 + m])), 3);
    row[m] = r;
  }
  const __m512 t0 = _mm512_unpacklo_ps(row[0], row[1]), t1 = _mm512_unpackhi_ps(row[0], row[1]);
  const __m512 t2 = _mm512_unpacklo_ps(row[2], row[3]), t3 = _mm512_unpackhi_ps(row[2], row[3]);
  return {_mm512_shuffle_ps(t0, t2, 0x44), _mm512_shuffle_ps(t0, t2, 0xEE), _mm512_shuffle_ps(t1, t3, 0x44)};
}

/// The four floats of p[j[k]] for the 16 lanes (16-byte records): the same
/// loads and transpose as loadTriples, all four rows kept.
struct Quads {
  __m512 x, y, z, w;
};
SPH_AVX512 inline Quads loadQuads(const LaneMajorPairs::PositionAndQ* p, const std::uint32_t* j) {
  const auto* base = reinterpret_cast<const float*>(p);
  __m512 row[4];
  for (int m = 0; m < 4; ++m) {
    __m512 r = _mm512_castps128_ps512(_mm_load_ps(base + 4 * std::size_t(j[m])));
    r = _mm512_insertf32x4(r, _mm_load_ps(base + 4 * std::size_t(j[4 + m])), 1);
    r = _mm512_insertf32x4(r, _mm_load_ps(base + 4 * std::size_t(j[8 + m])), 2);
    r = _mm512_insertf32x4(r, _mm_load_ps(base + 4 * std::size_t(j[12 + m])), 3);
    row[m] = r;
  }
  const __m512 t0 = _mm512_unpacklo_ps(row[0], row[1]), t1 = _mm512_unpackhi_ps(row[0], row[1]);
  const __m512 t2 = _mm512_unpacklo_ps(row[2], row[3]), t3 = _mm512_unpackhi_ps(row[2], row[3]);
  return {_mm512_shuffle_ps(t0, t2, 0x44), _mm512_shuffle_ps(t0, t2, 0xEE), _mm512_shuffle_ps(t1, t3, 0x44),
          _mm512_shuffle_ps(t1, t3, 0xEE)};
}

/// The particles [begin, end) of a block, one a lane, and `begin` in the
/// lanes past `end` (a valid index; those lanes are masked out of every sum).
struct OwnIndices {
  std::uint32_t index[16];
  OwnIndices(std::size_t begin, std::size_t end) {
    for (std::size_t k = 0; k < 16; ++k) index[k] = static_cast<std::uint32_t>(begin + k < end ? begin + k : begin);
  }
};

/// The block's own particles' triples.
SPH_AVX512 inline Triples ownTriples(const Block& b, const Vec3* v) {
  return loadTriples(v, OwnIndices(b.begin, b.begin + b.end).index);
}

struct Distance {
  __m512 rx, ry, rz, r;
};

/// r_ij = x_i - x_j and |r_ij| as Eigen's norm() rounds it: sqrt(x^2 + (y^2 + z^2)).
SPH_AVX512 inline Distance distanceOf(__mmask16 active, const Triples& xi, const Triples& xj) {
  Distance d;
  d.rx = _mm512_sub_ps(xi.x, xj.x);
  d.ry = _mm512_sub_ps(xi.y, xj.y);
  d.rz = _mm512_sub_ps(xi.z, xj.z);
  const __m512 r2 =
      _mm512_add_ps(_mm512_mul_ps(d.rx, d.rx), _mm512_add_ps(_mm512_mul_ps(d.ry, d.ry), _mm512_mul_ps(d.rz, d.rz)));
  d.r = _mm512_maskz_sqrt_ps(active, r2);
  return d;
}

/// W(r) as CubicSplineKernel::value() / WendlandC2Kernel::value() round it.
SPH_AVX512 inline __m512 kernelValue(const RadialKernel& w, __m512 r) {
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 q = _mm512_mul_ps(r, _mm512_set1_ps(w.invRadius));
  const __mmask16 inside = _mm512_cmp_ps_mask(q, one, _CMP_LT_OQ);  // value(): q >= 1 gives 0
  const __m512 s = _mm512_sub_ps(one, q);
  const __m512 f = _mm512_set1_ps(w.valueFactor);
  if (w.form == RadialKernel::Form::CubicSpline) {
    // q <= 1/2: f (6q^3 - 6q^2 + 1), as ((6 q) q) q - (6 q) q + 1; else f 2 s^3 as ((f 2) s) s) s.
    const __m512 six_q_q = _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(6.0f), q), q);
    const __m512 nearPart = _mm512_mul_ps(f, _mm512_add_ps(_mm512_sub_ps(_mm512_mul_ps(six_q_q, q), six_q_q), one));
    const __m512 f2 = _mm512_set1_ps(w.valueFactor * 2.0f);
    const __m512 farPart = _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(f2, s), s), s);
    const __mmask16 nearer = _mm512_cmp_ps_mask(q, _mm512_set1_ps(0.5f), _CMP_LE_OQ);
    return _mm512_maskz_mov_ps(inside, _mm512_mask_blend_ps(nearer, farPart, nearPart));
  }
  // f s2 s2 (1 + 4 q), s2 = s s.
  const __m512 s2 = _mm512_mul_ps(s, s);
  const __m512 value = _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(f, s2), s2),
                                     _mm512_add_ps(one, _mm512_mul_ps(_mm512_set1_ps(4.0f), q)));
  return _mm512_maskz_mov_ps(inside, value);
}

/// dW/dr as CubicSplineKernel::derivative() / WendlandC2Kernel::derivative() round it.
SPH_AVX512 inline __m512 kernelDerivative(const RadialKernel& w, __m512 r) {
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 q = _mm512_mul_ps(r, _mm512_set1_ps(w.invRadius));
  const __mmask16 inside = _mm512_cmp_ps_mask(q, one, _CMP_LT_OQ);
  const __m512 s = _mm512_sub_ps(one, q);
  const __m512 g = _mm512_set1_ps(w.derivativeFactor);
  if (w.form == RadialKernel::Form::CubicSpline) {
    // q <= 1/2: (g q)(3 q - 2); else ((-g) s) s.
    const __m512 nearPart =
        _mm512_mul_ps(_mm512_mul_ps(g, q), _mm512_sub_ps(_mm512_mul_ps(_mm512_set1_ps(3.0f), q), _mm512_set1_ps(2.0f)));
    const __m512 farPart = _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(-w.derivativeFactor), s), s);
    const __mmask16 nearer = _mm512_cmp_ps_mask(q, _mm512_set1_ps(0.5f), _CMP_LE_OQ);
    return _mm512_maskz_mov_ps(inside, _mm512_mask_blend_ps(nearer, farPart, nearPart));
  }
  // ((g q) s) s) s.
  return _mm512_maskz_mov_ps(inside, _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(g, q), s), s), s));
}

/// gradW.gradient(r_ij, |r_ij|) in the lanes of `active`, rounded as it
/// rounds it: (dW/dr / r) r_ij, zero at r = 0.
SPH_AVX512 inline Triples gradientOf(const RadialKernel& gradW, __mmask16 active, __m512 rx, __m512 ry, __m512 rz) {
  const __m512 r2 = _mm512_add_ps(_mm512_mul_ps(rx, rx), _mm512_add_ps(_mm512_mul_ps(ry, ry), _mm512_mul_ps(rz, rz)));
  const __m512 r = _mm512_maskz_sqrt_ps(active, r2);
  const __mmask16 apart = _mm512_mask_cmp_ps_mask(active, r, _mm512_setzero_ps(), _CMP_GT_OQ);
  const __m512 factor = _mm512_maskz_div_ps(apart, kernelDerivative(gradW, r), r);
  return {_mm512_maskz_mul_ps(apart, factor, rx), _mm512_maskz_mul_ps(apart, factor, ry),
          _mm512_maskz_mul_ps(apart, factor, rz)};
}

/// Writes lane k of (x, y, z) to out[k], k < count.
SPH_AVX512 inline void storeTriples(__m512 x, __m512 y, __m512 z, std::size_t count, Vec3* out) {
  alignas(64) float xs[16], ys[16], zs[16];
  _mm512_store_ps(xs, x);
  _mm512_store_ps(ys, y);
  _mm512_store_ps(zs, z);
  for (std::size_t k = 0; k < count; ++k) out[k] = Vec3(xs[k], ys[k], zs[k]);
}

}  // namespace

bool fluidPairSumsVectorised(const Executor& executor, std::size_t particles, std::size_t pairs) {
  // The gathers index with 32-bit signed lanes: 3 j for positions, list
  // entries relative to a block's first.
  constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  return executor.pairLoops() == PairLoops::Fastest && cpuHasAvx512() && 3 * particles < kMax && pairs < kMax;
}

SPH_AVX512 void fluidDensitySums(const RadialKernel& w, const Vec3* x, const NeighborList& pairs, std::size_t begin,
                                 std::size_t end, Real* sums) {
  Block b;
  startBlock(pairs, begin, end, b);
  const Triples xi = ownTriples(b, x);
  __m512 sum = _mm512_setzero_ps();
  for (std::uint32_t from = 0; from < b.longest; from += Block::kStretch) {
    const std::uint32_t steps = b.transpose(from);
    for (std::uint32_t t = 0; t < steps; ++t) {
      const __mmask16 active = activeAt(b, from + t);
      const Distance d = distanceOf(active, xi, loadTriples(x, b.j + 16 * t));
      sum = _mm512_mask_add_ps(sum, active, sum, kernelValue(w, d.r));
    }
  }
  alignas(64) float out[16];
  _mm512_store_ps(out, sum);
  for (std::size_t k = 0; k < end - begin; ++k) sums[k] = out[k];
}

SPH_AVX512 void fluidForceSums(const RadialKernel& gradW, const FluidForceInputs& in, const NeighborList& pairs,
                               std::size_t begin, std::size_t end, Vec3* pressureSums, Vec3* viscositySums) {
  Block b;
  startBlock(pairs, begin, end, b);
  const Triples xi = ownTriples(b, in.x);
  const Triples vi = ownTriples(b, in.v);
  const Triples scalarsi = ownTriples(b, in.ownAndDensity);
  const __m512 owni = scalarsi.x, rhoi = scalarsi.y;
  const bool pressure = in.pressure;
  const __m512 mass = _mm512_set1_ps(in.mass);
  const __m512 radiusV = _mm512_set1_ps(in.viscosityRadius);
  const __m512 laplacianFactor = _mm512_set1_ps(in.viscosityLaplacianFactor);
  __m512 px = _mm512_setzero_ps(), py = _mm512_setzero_ps(), pz = _mm512_setzero_ps();
  __m512 vx = _mm512_setzero_ps(), vy = _mm512_setzero_ps(), vz = _mm512_setzero_ps();
  for (std::uint32_t from = 0; from < b.longest; from += Block::kStretch) {
    const std::uint32_t steps = b.transpose(from);
    for (std::uint32_t t = 0; t < steps; ++t) {
      const __mmask16 active = activeAt(b, from + t);
      const std::uint32_t* js = b.j + 16 * t;
      const Distance d = distanceOf(active, xi, loadTriples(in.x, js));
      const Triples scalarsj = loadTriples(in.ownAndDensity, js);
      if (pressure) {
        // m (own_i + own_j) * gradient, gradient = (dW/dr / r) r_ij, zero at r = 0.
        const __m512 ownj = scalarsj.x;
        const __m512 c = _mm512_mul_ps(mass, _mm512_add_ps(owni, ownj));
        const __mmask16 apart = _mm512_mask_cmp_ps_mask(active, d.r, _mm512_setzero_ps(), _CMP_GT_OQ);
        const __m512 factor = _mm512_maskz_div_ps(apart, kernelDerivative(gradW, d.r), d.r);
        px = _mm512_mask_add_ps(px, active, px, _mm512_mul_ps(c, _mm512_maskz_mul_ps(apart, factor, d.rx)));
        py = _mm512_mask_add_ps(py, active, py, _mm512_mul_ps(c, _mm512_maskz_mul_ps(apart, factor, d.ry)));
        pz = _mm512_mask_add_ps(pz, active, pz, _mm512_mul_ps(c, _mm512_maskz_mul_ps(apart, factor, d.rz)));
      }
      if (in.viscous) {
        // lap W / (rho_i + rho_j) * (v_j - v_i), lap W = C (R - r), zero from R on.
        const __m512 rhoj = scalarsj.y;
        const __mmask16 within = _mm512_cmp_ps_mask(d.r, radiusV, _CMP_LT_OQ);
        const __m512 laplacian = _mm512_maskz_mul_ps(within, laplacianFactor, _mm512_sub_ps(radiusV, d.r));
        const __m512 c = _mm512_maskz_div_ps(active, laplacian, _mm512_add_ps(rhoi, rhoj));
        const Triples vj = loadTriples(in.v, js);
        vx = _mm512_mask_add_ps(vx, active, vx, _mm512_mul_ps(c, _mm512_sub_ps(vj.x, vi.x)));
        vy = _mm512_mask_add_ps(vy, active, vy, _mm512_mul_ps(c, _mm512_sub_ps(vj.y, vi.y)));
        vz = _mm512_mask_add_ps(vz, active, vz, _mm512_mul_ps(c, _mm512_sub_ps(vj.z, vi.z)));
      }
    }
  }
  storeTriples(px, py, pz, end - begin, pressureSums);
  storeTriples(vx, vy, vz, end - begin, viscositySums);
}

namespace {

/// A block of DFSPH's lane-major pairs: its lanes, their list lengths and
/// its first entry.
struct LaneBlock {
  __mmask16 lanes;
  __m512i count;
  std::size_t begin, end;  // its particles
  std::uint32_t base, steps;
};

SPH_AVX512 inline LaneBlock laneBlockOf(const NeighborList& pairs, std::size_t particles, std::size_t block,
                                        const LaneMajorPairs& cache) {
  LaneBlock b;
  b.begin = block * 16;
  b.end = std::min(particles, b.begin + 16);
  const auto n = static_cast<unsigned>(b.end - b.begin);
  b.lanes = n >= 16 ? __mmask16(0xffff) : __mmask16((1u << n) - 1u);
  const std::uint32_t* offsets = pairs.offsets.data() + b.begin;
  b.count = _mm512_maskz_sub_epi32(b.lanes, _mm512_maskz_loadu_epi32(b.lanes, offsets + 1),
                                   _mm512_maskz_loadu_epi32(b.lanes, offsets));
  b.base = cache.start[block];
  b.steps = (cache.start[block + 1] - b.base) / 16;
  return b;
}

SPH_AVX512 inline __mmask16 activeAt(const LaneBlock& b, std::uint32_t step) {
  return _mm512_mask_cmpgt_epu32_mask(b.lanes, b.count, _mm512_set1_epi32(static_cast<int>(step)));
}

SPH_AVX512 inline Triples ownTriples(const LaneBlock& b, const Vec3* v) {
  return loadTriples(v, OwnIndices(b.begin, b.end).index);
}

}  // namespace

bool layOutLaneMajor(const NeighborList& pairs, std::size_t particles, std::span<const Vec3> all,
                     const Executor& executor, LaneMajorPairs& out) {
  const std::size_t blocks = (particles + 15) / 16;
  out.start.assign(blocks + 1, 0);
  executor.forEach(blocks, [&](std::size_t b) {
    std::uint32_t longest = 0;
    for (std::size_t i = b * 16; i < std::min(particles, b * 16 + 16); ++i)
      longest = std::max(longest, pairs.offsets[i + 1] - pairs.offsets[i]);
    out.start[b + 1] = 16 * longest;
  });
  std::size_t total = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    total += out.start[b + 1];
    if (total > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) return false;
    out.start[b + 1] = static_cast<std::uint32_t>(total);
  }
  out.j.resize(total);
  out.xq.resize(all.size());
  executor.forEach(all.size(), [&](std::size_t i) {
    out.xq[i] = LaneMajorPairs::PositionAndQ{all[i].x(), all[i].y(), all[i].z(), Real(0)};
  });
  executor.forEach(blocks, [&](std::size_t b) {
    const std::uint32_t base = out.start[b], steps = (out.start[b + 1] - base) / 16;
    for (std::size_t k = 0; k < 16; ++k) {
      const std::size_t i = b * 16 + k;
      const bool used = i < particles;
      const std::uint32_t* list = used ? pairs.indices.data() + pairs.offsets[i] : nullptr;
      const std::uint32_t length = used ? pairs.offsets[i + 1] - pairs.offsets[i] : 0;
      const auto self = static_cast<std::uint32_t>(used ? i : b * 16);
      for (std::uint32_t t = 0; t < steps; ++t) out.j[base + 16 * t + k] = t < length ? list[t] : self;
    }
  });
  return true;
}

SPH_AVX512 void dfsphFactorSums(const RadialKernel& gradW, Real mass, const Vec3* x, const NeighborList& pairs,
                                std::size_t particles, std::size_t block, LaneMajorPairs& cache, Vec3* sums,
                                Real* squares) {
  const LaneBlock b = laneBlockOf(pairs, particles, block, cache);
  const Triples xi = ownTriples(b, x);
  const __m512 m = _mm512_set1_ps(mass);
  __m512 sx = _mm512_setzero_ps(), sy = _mm512_setzero_ps(), sz = _mm512_setzero_ps(), sq = _mm512_setzero_ps();
  for (std::uint32_t t = 0; t < b.steps; ++t) {
    const __mmask16 active = activeAt(b, t);
    const std::size_t at = b.base + 16 * std::size_t(t);
    const Distance d = distanceOf(active, xi, loadTriples(x, cache.j.data() + at));
    // gradW.gradient(r_ij, r): (dW/dr / r) r_ij, zero at r = 0 (and in empty entries).
    const __mmask16 apart = _mm512_mask_cmp_ps_mask(active, d.r, _mm512_setzero_ps(), _CMP_GT_OQ);
    const __m512 factor = _mm512_maskz_div_ps(apart, kernelDerivative(gradW, d.r), d.r);
    const __m512 gx = _mm512_maskz_mul_ps(apart, factor, d.rx), gy = _mm512_maskz_mul_ps(apart, factor, d.ry),
                 gz = _mm512_maskz_mul_ps(apart, factor, d.rz);
    // g = m gradient; sum += g; squares += |g|^2 = x^2 + (y^2 + z^2).
    const __m512 mx = _mm512_mul_ps(m, gx), my = _mm512_mul_ps(m, gy), mz = _mm512_mul_ps(m, gz);
    sx = _mm512_mask_add_ps(sx, active, sx, mx);
    sy = _mm512_mask_add_ps(sy, active, sy, my);
    sz = _mm512_mask_add_ps(sz, active, sz, mz);
    const __m512 g2 = _mm512_add_ps(_mm512_mul_ps(mx, mx), _mm512_add_ps(_mm512_mul_ps(my, my), _mm512_mul_ps(mz, mz)));
    sq = _mm512_mask_add_ps(sq, active, sq, g2);
  }
  storeTriples(sx, sy, sz, b.end - b.begin, sums);
  alignas(64) float out[16];
  _mm512_store_ps(out, sq);
  for (std::size_t k = 0; k < b.end - b.begin; ++k) squares[k] = out[k];
}

SPH_AVX512 void dfsphImpulseSums(const RadialKernel& gradW, Real mass, const NeighborList& pairs, std::size_t particles,
                                 std::size_t block, const LaneMajorPairs& cache, Vec3* dv) {
  const LaneBlock b = laneBlockOf(pairs, particles, block, cache);
  const Quads i = loadQuads(cache.xq.data(), OwnIndices(b.begin, b.end).index);
  const __m512 m = _mm512_set1_ps(mass);
  __m512 dx = _mm512_setzero_ps(), dy = _mm512_setzero_ps(), dz = _mm512_setzero_ps();
  for (std::uint32_t t = 0; t < b.steps; ++t) {
    const __mmask16 active = activeAt(b, t);
    const std::size_t at = b.base + 16 * std::size_t(t);
    const Quads j = loadQuads(cache.xq.data(), cache.j.data() + at);
    const Triples g =
        gradientOf(gradW, active, _mm512_sub_ps(i.x, j.x), _mm512_sub_ps(i.y, j.y), _mm512_sub_ps(i.z, j.z));
    // (m (q_i + q_j)) grad W_ij
    const __m512 c = _mm512_mul_ps(m, _mm512_add_ps(i.w, j.w));
    dx = _mm512_mask_add_ps(dx, active, dx, _mm512_mul_ps(c, g.x));
    dy = _mm512_mask_add_ps(dy, active, dy, _mm512_mul_ps(c, g.y));
    dz = _mm512_mask_add_ps(dz, active, dz, _mm512_mul_ps(c, g.z));
  }
  storeTriples(dx, dy, dz, b.end - b.begin, dv);
}

SPH_AVX512 void dfsphDensityRates(const RadialKernel& gradW, Real mass, const Vec3* v, const NeighborList& pairs,
                                  std::size_t particles, std::size_t block, const LaneMajorPairs& cache, Real* rates) {
  const LaneBlock b = laneBlockOf(pairs, particles, block, cache);
  const OwnIndices self(b.begin, b.end);
  const Quads xi = loadQuads(cache.xq.data(), self.index);
  const Triples vi = loadTriples(v, self.index);
  const __m512 m = _mm512_set1_ps(mass);
  __m512 rate = _mm512_setzero_ps();
  for (std::uint32_t t = 0; t < b.steps; ++t) {
    const __mmask16 active = activeAt(b, t);
    const std::size_t at = b.base + 16 * std::size_t(t);
    const std::uint32_t* js = cache.j.data() + at;
    const Quads xj = loadQuads(cache.xq.data(), js);
    const Triples g =
        gradientOf(gradW, active, _mm512_sub_ps(xi.x, xj.x), _mm512_sub_ps(xi.y, xj.y), _mm512_sub_ps(xi.z, xj.z));
    const Triples vj = loadTriples(v, js);
    // m (v_i - v_j) . grad W_ij, the dot product as x + (y + z).
    const __m512 ux = _mm512_sub_ps(vi.x, vj.x), uy = _mm512_sub_ps(vi.y, vj.y), uz = _mm512_sub_ps(vi.z, vj.z);
    const __m512 dot =
        _mm512_add_ps(_mm512_mul_ps(ux, g.x), _mm512_add_ps(_mm512_mul_ps(uy, g.y), _mm512_mul_ps(uz, g.z)));
    rate = _mm512_mask_add_ps(rate, active, rate, _mm512_mul_ps(m, dot));
  }
  alignas(64) float out[16];
  _mm512_store_ps(out, rate);
  for (std::size_t k = 0; k < b.end - b.begin; ++k) rates[k] = out[k];
}

#else  // no AVX-512 code in this build: the scalar loops run

bool fluidPairSumsVectorised(const Executor&, std::size_t, std::size_t) { return false; }
void fluidDensitySums(const RadialKernel&, const Vec3*, const NeighborList&, std::size_t, std::size_t, Real*) {}
void fluidForceSums(const RadialKernel&, const FluidForceInputs&, const NeighborList&, std::size_t, std::size_t, Vec3*,
                    Vec3*) {}

#endif

}  // namespace sph::detail
