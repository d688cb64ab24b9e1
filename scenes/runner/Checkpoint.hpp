#pragma once
/// Checkpoints of a scene run (--checkpoint-every, --resume): one binary
/// file, <out>/checkpoint.bin, written atomically (temporary file + rename),
/// the latest only.
///
///   "SPHCKPT\0"   magic, 8 bytes
///   u32           format version (kCheckpointVersion)
///   u32 u32       sizeof(Real), sizeof(btScalar) of the build that wrote it
///   string        scene name
///   string        parameter record: the physics flags, one "--flag value"
///                 per line (parameterRecord in SceneCommandLine.hpp)
///   u64 u64       payload size, payload FNV-1a 64-bit hash
///   payload       the runner's state, the Simulation's (SimulationState.hpp),
///                 then the scene's own (bodies, their output tables)
/// Numbers are stored in the machine's byte order (little-endian here); a
/// string or vector is a u64 count followed by its elements.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sph/SimulationState.hpp"
#include "sph/coupling/RigidBodyWorld.hpp"

namespace sph::scenes {

inline constexpr std::uint32_t kCheckpointVersion = 1;
inline constexpr const char* kCheckpointFileName = "checkpoint.bin";
/// On several MPI ranks: rank 0's list of the ranks' files (checkpointFile()).
inline constexpr const char* kCheckpointManifestName = "checkpoint.json";
/// The file rank `rank` of `ranks` writes: checkpoint.bin on one process,
/// checkpoint_<rank>.bin on several.
inline std::string checkpointFile(int rank, int ranks) {
  return ranks == 1 ? std::string(kCheckpointFileName) : "checkpoint_" + std::to_string(rank) + ".bin";
}

/// A checkpoint that cannot be used; what() is a one-line reason.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    m_bytes.append(p, sizeof(T));
  }
  void putString(std::string_view text) {
    put<std::uint64_t>(text.size());
    m_bytes.append(text.data(), text.size());
  }
  void putBytes(std::span<const std::byte> bytes) {
    put<std::uint64_t>(bytes.size());
    m_bytes.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  /// Vectors of numbers or of Vec3 (stored as their scalars).
  template <class T>
  void putVector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    for (const T& v : values) putValue(v);
  }
  const std::string& bytes() const { return m_bytes; }

 private:
  template <class T>
  void putValue(const T& v) {
    if constexpr (std::is_same_v<T, Vec3>) {
      put(v.x());
      put(v.y());
      put(v.z());
    } else {
      put(v);
    }
  }
  std::string m_bytes;
};

/// Reads what CheckpointWriter wrote; throws CheckpointError("truncated") on
/// reading past the end.
class CheckpointReader {
 public:
  explicit CheckpointReader(std::string_view bytes) : m_bytes(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  std::string getString() {
    const std::size_t n = count(1);
    return std::string(take(n), n);
  }
  std::vector<std::byte> getBytes() {
    const std::size_t n = count(1);
    const char* p = take(n);
    std::vector<std::byte> out(n);
    if (n) std::memcpy(out.data(), p, n);
    return out;
  }
  template <class T>
  std::vector<T> getVector() {
    const std::size_t n = count(std::is_same_v<T, Vec3> ? 3 * sizeof(Real) : sizeof(T));
    std::vector<T> out;
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      if constexpr (std::is_same_v<T, Vec3>) {
        const Real x = get<Real>(), y = get<Real>(), z = get<Real>();
        out.emplace_back(x, y, z);
      } else {
        out.push_back(get<T>());
      }
    }
    return out;
  }
  bool atEnd() const { return m_offset == m_bytes.size(); }
  std::size_t offset() const { return m_offset; }

 private:
  /// A count of elements of `elementSize` bytes that must fit in what is left.
  std::size_t count(std::size_t elementSize) {
    const auto n = get<std::uint64_t>();
    if (n > (m_bytes.size() - m_offset) / std::max<std::size_t>(elementSize, 1))
      throw CheckpointError("the checkpoint is corrupt (a length runs past its end)");
    return static_cast<std::size_t>(n);
  }
  const char* take(std::size_t n) {
    if (n > m_bytes.size() - m_offset) throw CheckpointError("the checkpoint is truncated");
    const char* p = m_bytes.data() + m_offset;
    m_offset += n;
    return p;
  }
  std::string_view m_bytes;
  std::size_t m_offset = 0;
};

/// Writes the header and `payload` to `file` atomically.
void writeCheckpoint(const std::filesystem::path& file, const std::string& scene, const std::string& parameters,
                     const std::string& payload);

/// Reads `file` and checks its magic, version, number types, hash, scene and
/// parameter record; returns the payload. Throws CheckpointError with a
/// one-line reason (naming the first flag that differs).
std::shared_ptr<const std::string> readCheckpoint(const std::filesystem::path& file, const std::string& scene,
                                                  const std::string& parameters);

void putSimulationState(CheckpointWriter& out, const SimulationState& state);
SimulationState getSimulationState(CheckpointReader& in);

/// Every body of `world`, bit for bit (see RigidBodyState for what Bullet
/// keeps besides).
void putBodyStates(CheckpointWriter& out, const coupling::RigidBodyWorld& world);
/// Throws CheckpointError if the body count differs.
void restoreBodyStates(CheckpointReader& in, coupling::RigidBodyWorld& world);

}  // namespace sph::scenes
