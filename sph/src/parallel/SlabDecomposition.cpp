#include "sph/parallel/SlabDecomposition.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sph/NeighborList.hpp"

namespace sph {

namespace {

/// Bins of the histogram that places the borders: a border lands within
/// 1/4096 of the fluid's extent of the even split.
constexpr int kHistogramBins = 4096;

MPI_Datatype realType() { return sizeof(Real) == sizeof(float) ? MPI_FLOAT : MPI_DOUBLE; }

/// Which fields of the store `names` are, in the store's order.
std::vector<std::size_t> fieldIndices(const ParticleStore& store, std::span<const std::string_view> names) {
  std::vector<std::size_t> out;
  const auto& fields = store.fields();
  for (std::size_t k = 0; k < fields.size(); ++k)
    for (const std::string_view name : names)
      if (fields[k]->name() == name) {
        out.push_back(k);
        break;
      }
  if (out.size() != names.size()) {
    for (const std::string_view name : names)
      if (std::none_of(fields.begin(), fields.end(), [&](const auto& f) { return f->name() == name; }))
        throw std::logic_error("halo exchange of a field the fluid does not have: '" + std::string(name) + "'");
  }
  return out;
}

std::vector<std::size_t> allFields(const ParticleStore& store) {
  std::vector<std::size_t> out(store.fields().size());
  std::iota(out.begin(), out.end(), std::size_t(0));
  return out;
}

std::size_t bytesPerParticle(const ParticleStore& store, const std::vector<std::size_t>& fields) {
  std::size_t bytes = 0;
  for (const std::size_t f : fields) bytes += store.fields()[f]->valueSize();
  return bytes;
}

int checkedInt(std::size_t value) {
  if (value > std::size_t(std::numeric_limits<int>::max()))
    throw std::runtime_error("a message between ranks passed 2 GiB: use more ranks");
  return static_cast<int>(value);
}

/// The `fields` of the particles lists[q] for each rank q, rank after rank.
struct Packed {
  std::vector<std::byte> bytes;
  std::vector<int> counts, displacements;
};
Packed pack(const ParticleStore& store, const std::vector<std::size_t>& fields,
            const std::vector<std::vector<std::uint32_t>>& lists) {
  Packed out;
  for (const auto& list : lists) {
    out.displacements.push_back(checkedInt(out.bytes.size()));
    for (const std::size_t f : fields) store.fields()[f]->pack(list, out.bytes);
    out.counts.push_back(checkedInt(out.bytes.size()) - out.displacements.back());
  }
  return out;
}

/// Sends `packed` and receives from each rank q `from[q]` particles'
/// `fields`, unpacked rank by rank from index `first` on (the store must
/// have room). Returns the bytes sent.
std::uint64_t transfer(MPI_Comm comm, ParticleStore& store, const std::vector<std::size_t>& fields,
                       const Packed& packed, const std::vector<int>& from, std::size_t first) {
  const std::size_t ranks = from.size();
  const std::size_t perParticle = bytesPerParticle(store, fields);
  std::vector<int> counts(ranks), displacements(ranks);
  std::size_t total = 0;
  for (std::size_t q = 0; q < ranks; ++q) {
    displacements[q] = checkedInt(total);
    counts[q] = checkedInt(std::size_t(from[q]) * perParticle);
    total += std::size_t(counts[q]);
  }
  std::vector<std::byte> in(total);
  MPI_Alltoallv(packed.bytes.data(), packed.counts.data(), packed.displacements.data(), MPI_BYTE, in.data(),
                counts.data(), displacements.data(), MPI_BYTE, comm);
  std::size_t at = first;
  for (std::size_t q = 0; q < ranks; ++q) {
    std::size_t offset = std::size_t(displacements[q]);
    for (const std::size_t f : fields) {
      const std::size_t bytes = std::size_t(from[q]) * store.fields()[f]->valueSize();
      offset += store.fields()[f]->unpack(at, std::span<const std::byte>(in.data() + offset, bytes));
    }
    at += std::size_t(from[q]);
  }
  return packed.bytes.size();
}

/// How many particles each rank sends this one, from the lists' sizes.
std::vector<int> exchangeCounts(MPI_Comm comm, const std::vector<std::vector<std::uint32_t>>& lists) {
  const int ranks = static_cast<int>(lists.size());
  std::vector<int> send(ranks), receive(ranks);
  for (int q = 0; q < ranks; ++q) send[q] = checkedInt(lists[q].size());
  MPI_Alltoall(send.data(), 1, MPI_INT, receive.data(), 1, MPI_INT, comm);
  return receive;
}

/// Sends out[q] to rank q, for every q; returns what every rank sent this
/// one, in rank order (T trivially copyable).
template <class T>
std::vector<T> exchangeItems(MPI_Comm comm, const std::vector<std::vector<T>>& out) {
  const std::size_t ranks = out.size();
  std::vector<int> sendCounts(ranks), sendAt(ranks), receiveCounts(ranks), receiveAt(ranks);
  std::vector<std::byte> packed;
  for (std::size_t q = 0; q < ranks; ++q) {
    sendAt[q] = checkedInt(packed.size());
    sendCounts[q] = checkedInt(out[q].size() * sizeof(T));
    const auto* bytes = reinterpret_cast<const std::byte*>(out[q].data());
    packed.insert(packed.end(), bytes, bytes + out[q].size() * sizeof(T));
  }
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, receiveCounts.data(), 1, MPI_INT, comm);
  std::size_t total = 0;
  for (std::size_t q = 0; q < ranks; ++q) {
    receiveAt[q] = checkedInt(total);
    total += std::size_t(receiveCounts[q]);
  }
  std::vector<T> in(total / sizeof(T));
  MPI_Alltoallv(packed.data(), sendCounts.data(), sendAt.data(), MPI_BYTE, in.data(), receiveCounts.data(),
                receiveAt.data(), MPI_BYTE, comm);
  return in;
}

/// Every rank's `mine`, in rank order, on every rank (T trivially copyable).
template <class T>
std::vector<T> gatherItems(MPI_Comm comm, const std::vector<T>& mine) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int bytes = checkedInt(mine.size() * sizeof(T));
  std::vector<int> counts(static_cast<std::size_t>(ranks)), at(static_cast<std::size_t>(ranks));
  MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  std::size_t total = 0;
  for (std::size_t q = 0; q < counts.size(); ++q) {
    at[q] = checkedInt(total);
    total += std::size_t(counts[q]);
  }
  std::vector<T> all(total / sizeof(T));
  MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE, comm);
  return all;
}

}  // namespace

SlabDecomposition::SlabDecomposition(MPI_Comm comm, SlabSettings settings) : m_comm(comm), m_settings(settings) {
  if (!(settings.rebalanceImbalance >= 1)) throw std::invalid_argument("the rebalance threshold must be >= 1");
  MPI_Comm_rank(comm, &m_rank);
  MPI_Comm_size(comm, &m_ranks);
  m_haloSend.resize(std::size_t(m_ranks));
  m_haloReceive.assign(std::size_t(m_ranks), 0);
  m_stats.ranks = m_ranks;
  m_stats.rebalanceImbalance = settings.rebalanceImbalance;
}

int SlabDecomposition::ownerOf(Real coordinate) const {
  return static_cast<int>(std::upper_bound(m_cuts.begin(), m_cuts.end(), coordinate) - m_cuts.begin());
}

bool SlabDecomposition::withinReach(int q, Real coordinate) const {
  const Real reach = gridCellSizeFor(m_haloWidth);  // as buildHalo()
  return (q == 0 || coordinate >= m_cuts[std::size_t(q - 1)] - reach) &&
         (q + 1 == m_ranks || coordinate < m_cuts[std::size_t(q)] + reach);
}

void SlabDecomposition::placeCuts(const Fluid& fluid, bool global) {
  const auto x = fluid.positions();
  const std::size_t n = fluid.size();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min(lo, double(x[i][m_axis]));
    hi = std::max(hi, double(x[i][m_axis]));
  }
  if (global) {
    MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, m_comm);
    MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, m_comm);
  }
  const double width = std::max(hi - lo, 1e-12) / kHistogramBins;
  std::vector<std::uint64_t> counts(kHistogramBins, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto bin = static_cast<long>((double(x[i][m_axis]) - lo) / width);
    ++counts[std::size_t(std::clamp(bin, 0L, long(kHistogramBins - 1)))];
  }
  if (global) MPI_Allreduce(MPI_IN_PLACE, counts.data(), kHistogramBins, MPI_UINT64_T, MPI_SUM, m_comm);
  const std::uint64_t total = std::accumulate(counts.begin(), counts.end(), std::uint64_t(0));
  // Border k where the running count reaches (k + 1) total / ranks, linear
  // within its bin.
  m_cuts.assign(std::size_t(m_ranks - 1), Real(0));
  std::uint64_t below = 0;
  int bin = 0;
  for (int k = 0; k + 1 < m_ranks; ++k) {
    const double target = double(total) * double(k + 1) / double(m_ranks);
    while (bin < kHistogramBins && double(below + counts[std::size_t(bin)]) < target)
      below += counts[std::size_t(bin++)];
    const double inBin = bin < kHistogramBins && counts[std::size_t(bin)] > 0
                             ? (target - double(below)) / double(counts[std::size_t(bin)])
                             : 0.0;
    m_cuts[std::size_t(k)] = static_cast<Real>(lo + (double(bin) + inBin) * width);
  }
  m_stats.cuts.assign(m_cuts.begin(), m_cuts.end());
}

void SlabDecomposition::distribute(Fluid& fluid, const Aabb& region, Real haloWidth) {
  if (!(haloWidth > 0)) throw std::invalid_argument("the halo width must be positive");
  m_haloWidth = haloWidth;
  m_stats.haloWidth = haloWidth;
  const double begin = MPI_Wtime();
  // Every rank holds every particle: the same axis and borders everywhere.
  const auto x = fluid.positions();
  const Vec3 extent = region.size();
  m_axis = 0;
  for (int a = 1; a < 3; ++a)
    if (extent[a] > extent[m_axis]) m_axis = a;
  m_stats.axis = m_axis;
  placeCuts(fluid, false);
  std::vector<std::uint64_t> owned(static_cast<std::size_t>(m_ranks), 0);
  std::unique_ptr<bool[]> keep(new bool[fluid.size()]);
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const int owner = ownerOf(x[i][m_axis]);
    ++owned[std::size_t(owner)];
    keep[i] = owner == m_rank;
  }
  for (int q = 0; q < m_ranks; ++q)
    if (owned[std::size_t(q)] == 0)
      throw std::invalid_argument(std::to_string(m_ranks) + " ranks for " + std::to_string(fluid.size()) +
                                  " fluid particles leave rank " + std::to_string(q) +
                                  " without particles: use fewer ranks or a finer --dx");
  fluid.store().compact(std::span<const bool>(keep.get(), fluid.size()));
  m_stats.ownedParticles = fluid.size();
  m_stats.migrateSeconds += MPI_Wtime() - begin;
}

void SlabDecomposition::migrate(Fluid& fluid) {
  if (fluid.ghostCount() != 0) throw std::logic_error("migrate() with ghosts present");
  const double begin = MPI_Wtime();
  // Load balance: the borders move when the largest share passes the limit.
  double own = double(fluid.size());
  double largest = own, total = own;
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, m_comm);
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_DOUBLE, MPI_SUM, m_comm);
  if (total > 0 && largest > m_settings.rebalanceImbalance * total / m_ranks) {
    placeCuts(fluid, true);
    ++m_stats.rebalances;
  }
  const auto x = fluid.positions();
  std::vector<std::vector<std::uint32_t>> outgoing(static_cast<std::size_t>(m_ranks));
  std::unique_ptr<bool[]> keep(new bool[fluid.size()]);
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const int owner = ownerOf(x[i][m_axis]);
    keep[i] = owner == m_rank;
    if (!keep[i]) outgoing[std::size_t(owner)].push_back(static_cast<std::uint32_t>(i));
  }
  const std::vector<int> from = exchangeCounts(m_comm, outgoing);
  ParticleStore& store = fluid.store();
  // Pack before dropping the leavers, then append the arrivals.
  const std::vector<std::size_t> fields = allFields(store);
  const Packed packed = pack(store, fields, outgoing);
  store.compact(std::span<const bool>(keep.get(), store.size()));
  const std::size_t first = store.size();
  const std::size_t arriving = std::accumulate(from.begin(), from.end(), std::size_t(0));
  store.resize(first + arriving);
  transfer(m_comm, store, fields, packed, from, first);
  m_stats.migratedParticles += arriving;
  m_stats.ownedParticles = fluid.size();
  m_stats.migrateSeconds += MPI_Wtime() - begin;
}

void SlabDecomposition::buildHalo(Fluid& fluid) {
  const double begin = MPI_Wtime();
  const auto x = fluid.positions();
  // A particle is a ghost of every rank whose slab lies within the halo
  // width of it (a little more: the neighbour test's own rounding margin).
  const Real reach = gridCellSizeFor(m_haloWidth);
  for (auto& list : m_haloSend) list.clear();
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const Real c = x[i][m_axis];
    for (int q = m_rank - 1; q >= 0 && c < m_cuts[std::size_t(q)] + reach; --q)
      m_haloSend[std::size_t(q)].push_back(static_cast<std::uint32_t>(i));
    for (int q = m_rank + 1; q < m_ranks && c >= m_cuts[std::size_t(q - 1)] - reach; ++q)
      m_haloSend[std::size_t(q)].push_back(static_cast<std::uint32_t>(i));
  }
  m_haloReceive = exchangeCounts(m_comm, m_haloSend);
  const std::size_t ghosts = std::accumulate(m_haloReceive.begin(), m_haloReceive.end(), std::size_t(0));
  const std::size_t first = fluid.sizeWithGhosts();
  fluid.addGhosts(ghosts);
  const std::vector<std::size_t> fields = allFields(fluid.store());
  m_stats.haloBytesSent +=
      transfer(m_comm, fluid.store(), fields, pack(fluid.store(), fields, m_haloSend), m_haloReceive, first);
  m_stats.ghostParticles = ghosts;
  m_stats.ghostSum += ghosts;
  ++m_stats.halos;
  m_stats.haloSeconds += MPI_Wtime() - begin;
}

void SlabDecomposition::exchange(Fluid& fluid, std::span<const std::string_view> fields) {
  const double begin = MPI_Wtime();
  const std::vector<std::size_t> indices = fieldIndices(fluid.store(), fields);
  m_stats.haloBytesSent +=
      transfer(m_comm, fluid.store(), indices, pack(fluid.store(), indices, m_haloSend), m_haloReceive, fluid.size());
  m_stats.haloSeconds += MPI_Wtime() - begin;
}

double SlabDecomposition::sum(double local) const {
  const std::vector<double> parts = allValues(local);
  double total = 0;
  for (const double part : parts) total += part;  // in rank order: the same everywhere
  return total;
}

std::size_t SlabDecomposition::gatherAll(Fluid& fluid) const {
  if (fluid.ghostCount() != 0) throw std::logic_error("gatherAll() with ghosts present");
  const double begin = MPI_Wtime();
  // Every rank sends all its own particles to every other.
  std::vector<std::uint32_t> everyone(fluid.size());
  std::iota(everyone.begin(), everyone.end(), 0u);
  std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(m_ranks), everyone);
  lists[std::size_t(m_rank)].clear();
  const std::vector<int> from = exchangeCounts(m_comm, lists);
  ParticleStore& store = fluid.store();
  const std::vector<std::size_t> fields = allFields(store);
  const Packed packed = pack(store, fields, lists);
  const std::size_t first = store.size();
  const std::size_t others = std::accumulate(from.begin(), from.end(), std::size_t(0));
  store.resize(first + others);
  transfer(m_comm, store, fields, packed, from, first);
  m_gatherSeconds += MPI_Wtime() - begin;
  ++m_gathers;
  return others;
}

bool SlabDecomposition::shareWalls(StaticBoundary& walls) {
  if (m_wallsShared && m_wallAxis == m_axis && m_wallCuts == m_cuts) return false;
  const double begin = MPI_Wtime();
  const auto x = walls.positions();
  std::vector<StaticBoundary::Particle> held;
  if (!m_wallsShared) {  // the start: every rank built the whole boundary
    if (!walls.holdsWhole()) throw std::logic_error("shareWalls(): the first call needs the whole boundary");
    for (std::size_t b = 0; b < walls.size(); ++b)
      if (withinReach(m_rank, x[b][m_axis])) held.push_back(walls.particle(b));
  } else {
    // The borders moved: each wall particle goes from its owner under the
    // old borders (it holds every particle of its slab) to every rank that
    // reaches it under the new ones, itself included.
    std::vector<std::vector<StaticBoundary::Particle>> out(static_cast<std::size_t>(m_ranks));
    for (std::size_t b = 0; b < walls.size(); ++b) {
      const Real old = x[b][m_wallAxis];
      if (std::upper_bound(m_wallCuts.begin(), m_wallCuts.end(), old) - m_wallCuts.begin() != m_rank) continue;
      const Real c = x[b][m_axis];
      const int owner = ownerOf(c);
      for (int q = owner; q >= 0 && withinReach(q, c); --q) out[std::size_t(q)].push_back(walls.particle(b));
      for (int q = owner + 1; q < m_ranks && withinReach(q, c); ++q) out[std::size_t(q)].push_back(walls.particle(b));
    }
    held = exchangeItems(m_comm, out);
  }
  walls.assign(std::move(held));
  m_wallsShared = true;
  m_wallAxis = m_axis;
  m_wallCuts = m_cuts;
  m_stats.heldWalls = walls.size();
  m_stats.wholeWalls = walls.wholeSize();
  ++m_stats.wallShares;
  m_stats.migrateSeconds += MPI_Wtime() - begin;
  return true;
}

StaticBoundary SlabDecomposition::gatherWalls(const StaticBoundary& held, std::span<const Vec3> forces,
                                              std::vector<Vec3>& wholeForces) const {
  const double begin = MPI_Wtime();
  if (!forces.empty() && forces.size() != held.size())
    throw std::logic_error("gatherWalls(): one force per held wall particle, or none");
  int withForces = forces.empty() ? 0 : 1;  // a rank that holds no wall has none
  MPI_Allreduce(MPI_IN_PLACE, &withForces, 1, MPI_INT, MPI_MAX, m_comm);
  struct Part {
    StaticBoundary::Particle particle;
    Vec3 force;
  };
  std::vector<Part> mine(held.size());
  for (std::size_t b = 0; b < held.size(); ++b)
    mine[b] = Part{held.particle(b), forces.empty() ? Vec3::Zero() : forces[b]};
  const std::vector<Part> all = gatherItems(m_comm, mine);
  // By id: the first copy's data, and every copy's force added in rank order.
  const std::size_t n = held.wholeSize();
  std::vector<char> seen(n, 0);
  std::vector<StaticBoundary::Particle> byId(n);
  std::vector<Vec3> forceById(n, Vec3::Zero());
  for (const Part& part : all) {
    const std::uint32_t id = part.particle.id;
    if (!seen[id]) byId[id] = part.particle;
    seen[id] = 1;
    forceById[id] += part.force;
  }
  std::vector<StaticBoundary::Particle> particles;
  wholeForces.clear();
  for (std::size_t id = 0; id < n; ++id) {
    if (!seen[id]) continue;
    particles.push_back(byId[id]);
    if (withForces) wholeForces.push_back(forceById[id]);
  }
  StaticBoundary whole = held;
  whole.assign(std::move(particles));
  m_gatherSeconds += MPI_Wtime() - begin;
  return whole;
}

std::vector<double> SlabDecomposition::allValues(double local) const {
  std::vector<double> values(static_cast<std::size_t>(m_ranks));
  MPI_Allgather(&local, 1, MPI_DOUBLE, values.data(), 1, MPI_DOUBLE, m_comm);
  return values;
}

double SlabDecomposition::max(double local) const {
  MPI_Allreduce(MPI_IN_PLACE, &local, 1, MPI_DOUBLE, MPI_MAX, m_comm);
  return local;
}

void SlabDecomposition::sum(std::span<Vec3> values) const {
  const std::size_t n = values.size() * 3;
  std::vector<Real> mine(n), all(n * std::size_t(m_ranks));
  for (std::size_t k = 0; k < values.size(); ++k)
    for (int a = 0; a < 3; ++a) mine[3 * k + std::size_t(a)] = values[k][a];
  MPI_Allgather(mine.data(), checkedInt(n), realType(), all.data(), checkedInt(n), realType(), m_comm);
  for (std::size_t k = 0; k < values.size(); ++k) {
    Vec3 total = Vec3::Zero();
    for (int q = 0; q < m_ranks; ++q)
      for (int a = 0; a < 3; ++a) total[a] += all[std::size_t(q) * n + 3 * k + std::size_t(a)];
    values[k] = total;
  }
}

void SlabDecomposition::sum(std::span<double> values) const {
  const std::size_t n = values.size();
  std::vector<double> all(n * std::size_t(m_ranks));
  MPI_Allgather(values.data(), checkedInt(n), MPI_DOUBLE, all.data(), checkedInt(n), MPI_DOUBLE, m_comm);
  for (std::size_t k = 0; k < n; ++k) {
    double total = 0;
    for (int q = 0; q < m_ranks; ++q) total += all[std::size_t(q) * n + k];
    values[k] = total;
  }
}

std::vector<double> SlabDecomposition::gatherValues(std::span<const double> local) const {
  return gatherItems(m_comm, std::vector<double>(local.begin(), local.end()));
}

std::optional<Decomposition::RankText> firstOnAnyRank(MPI_Comm comm, const std::optional<std::string>& local) {
  int ranks = 1, rank = 0;
  MPI_Comm_size(comm, &ranks);
  MPI_Comm_rank(comm, &rank);
  int mine = local ? 1 : 0;
  std::vector<int> flags(static_cast<std::size_t>(ranks));
  MPI_Allgather(&mine, 1, MPI_INT, flags.data(), 1, MPI_INT, comm);
  const auto found = std::find(flags.begin(), flags.end(), 1);
  if (found == flags.end()) return std::nullopt;
  Decomposition::RankText out{static_cast<int>(found - flags.begin()),
                              rank == int(found - flags.begin()) ? *local : ""};
  int length = checkedInt(out.text.size());
  MPI_Bcast(&length, 1, MPI_INT, out.rank, comm);
  out.text.resize(std::size_t(length));
  MPI_Bcast(out.text.data(), length, MPI_CHAR, out.rank, comm);
  return out;
}

std::optional<Decomposition::RankText> SlabDecomposition::first(std::optional<std::string> local) const {
  return firstOnAnyRank(m_comm, local);
}

std::vector<double> SlabDecomposition::layout() const {
  std::vector<double> out{double(m_axis)};
  out.insert(out.end(), m_cuts.begin(), m_cuts.end());
  return out;
}

void SlabDecomposition::restoreLayout(std::span<const double> layout) {
  if (layout.size() != std::size_t(m_ranks) || !(layout[0] == 0 || layout[0] == 1 || layout[0] == 2))
    throw std::invalid_argument("the saved split has " + std::to_string(layout.empty() ? 0 : layout.size()) +
                                " slabs, this run " + std::to_string(m_ranks));
  m_axis = static_cast<int>(layout[0]);
  m_stats.axis = m_axis;
  m_cuts.assign(layout.begin() + 1, layout.end());
  m_stats.cuts.assign(m_cuts.begin(), m_cuts.end());
}

DecompositionStats SlabDecomposition::stats() const {
  DecompositionStats stats = m_stats;
  stats.gatherSeconds = m_gatherSeconds;
  stats.gathers = m_gathers;
  return stats;
}

}  // namespace sph
