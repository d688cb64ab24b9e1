#pragma once
/// Runs loops over particles on a fixed number of OpenMP threads.
///
/// Passed to every pass that loops over particles (no global thread state).
/// All loops use a static schedule: particle i is always handled by the same
/// chunk for a given thread count, and every per-particle result is computed
/// by exactly one thread in a fixed neighbour order, so the fluid's results
/// do not depend on the thread count. Sums over particles (energy,
/// statistics, convergence) go through deterministicSum(), in fixed blocks.

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sph {

/// How the sums over each particle's neighbours run where a vectorised loop
/// exists (forces/FluidPairSums.hpp): Fastest takes the CPU's widest vector
/// unit, several particles at a time, each summed in the scalar loop's order
/// with its rounding, so the results are the scalar loop's to the last bit;
/// Scalar runs one particle at a time (for measuring one against the other).
enum class PairLoops { Fastest, Scalar };

class Executor {
 public:
  /// threads <= 0 means "all hardware threads".
  explicit Executor(int threads = 1, PairLoops pairLoops = PairLoops::Fastest)
      : m_threads(threads > 0 ? threads : std::max(1, omp_get_num_procs())), m_pairLoops(pairLoops) {}

  int threads() const { return m_threads; }
  PairLoops pairLoops() const { return m_pairLoops; }

  /// Calls body(i) for i in [0, n).
  template <class Body>
  void forEach(std::size_t n, Body&& body) const {
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(m_threads)
    for (std::ptrdiff_t i = 0; i < count; ++i) body(static_cast<std::size_t>(i));
  }

  /// Splits [0, n) into threads() contiguous chunks in order and calls
  /// body(chunk, begin, end) once per chunk, each on its own thread.
  template <class Body>
  void forEachChunk(std::size_t n, Body&& body) const {
    const int chunks = m_threads;
#pragma omp parallel for schedule(static, 1) num_threads(m_threads)
    for (int c = 0; c < chunks; ++c) {
      const std::size_t begin = n * static_cast<std::size_t>(c) / static_cast<std::size_t>(chunks);
      const std::size_t end = n * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(chunks);
      body(c, begin, end);
    }
  }

  /// Maximum of value(i) over [0, n), or `initial` for n == 0.
  template <class Value>
  double reduceMax(std::size_t n, double initial, Value&& value) const {
    double result = initial;
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(m_threads) reduction(max : result)
    for (std::ptrdiff_t i = 0; i < count; ++i)
      result = std::max(result, static_cast<double>(value(static_cast<std::size_t>(i))));
    return result;
  }

  /// Sum of value(i) over [0, n) in double precision, in fixed blocks of
  /// kSumBlock summed in order: the same to the last bit for every thread
  /// count (for sums that decide something: convergence, the guard).
  static constexpr std::size_t kSumBlock = 4096;
  template <class Value>
  double deterministicSum(std::size_t n, Value&& value) const {
    const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
    std::vector<double> partial(blocks, 0.0);
    forEach(blocks, [&](std::size_t k) {
      double sum = 0;
      const std::size_t end = std::min(n, (k + 1) * kSumBlock);
      for (std::size_t i = k * kSumBlock; i < end; ++i) sum += static_cast<double>(value(i));
      partial[k] = sum;
    });
    double sum = 0;
    for (const double p : partial) sum += p;
    return sum;
  }

 private:
  int m_threads;
  PairLoops m_pairLoops;
};

}  // namespace sph
