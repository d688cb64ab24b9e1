#include "Checkpoint.hpp"

#include <fstream>
#include <sstream>

#include "sph/output/AtomicFile.hpp"

namespace sph::scenes {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '\0'};

/// FNV-1a, 64 bits: catches truncation and flipped bytes, not tampering.
std::uint64_t hashOf(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// "--dx 0.02" -> "--dx".
std::string flagOf(const std::string& line) { return line.substr(0, line.find(' ')); }

std::string describeMismatch(const std::string& saved, const std::string& current) {
  const auto a = linesOf(saved), b = linesOf(current);
  for (const std::string& line : a) {
    const std::string flag = flagOf(line);
    std::string now = "(no such flag)";
    for (const std::string& other : b)
      if (flagOf(other) == flag) now = other;
    if (now != line) {
      std::string message = "the checkpoint was written with ";
      message += line;
      message += ", this run has ";
      return message + now;
    }
  }
  for (const std::string& line : b) {
    bool known = false;
    for (const std::string& other : a) known = known || flagOf(other) == flagOf(line);
    if (!known) return "this run has " + line + ", which the checkpoint does not know";
  }
  return "the flags differ";
}

}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const std::string& scene, const std::string& parameters,
                     const std::string& payload) {
  CheckpointWriter header;
  for (const char c : kMagic) header.put(c);
  header.put<std::uint32_t>(kCheckpointVersion);
  header.put<std::uint32_t>(sizeof(Real));
  header.put<std::uint32_t>(sizeof(btScalar));
  header.putString(scene);
  header.putString(parameters);
  header.put<std::uint64_t>(payload.size());
  header.put<std::uint64_t>(hashOf(payload));
  output::writeFileAtomically(file, header.bytes() + payload);
}

std::shared_ptr<const std::string> readCheckpoint(const std::filesystem::path& file, const std::string& scene,
                                                  const std::string& parameters) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError("cannot read '" + file.string() + "'");
  std::ostringstream content;
  content << in.rdbuf();
  const std::string bytes = std::move(content).str();
  std::string where = "'";  // (appended: GCC 12 warns falsely on "'" + s + "'", -Wrestrict)
  where += file.string();
  where += "'";
  if (bytes.size() < sizeof(kMagic) || bytes.compare(0, sizeof(kMagic), std::string(kMagic, sizeof(kMagic))) != 0)
    throw CheckpointError(where + " is not a checkpoint");
  CheckpointReader header(std::string_view(bytes).substr(sizeof(kMagic)));
  std::uint64_t payloadSize = 0, hash = 0;
  std::string savedScene, savedParameters;
  try {
    const auto version = header.get<std::uint32_t>();
    if (version != kCheckpointVersion)
      throw CheckpointError(where + " has format version " + std::to_string(version) + ", this build reads " +
                            std::to_string(kCheckpointVersion));
    const auto realSize = header.get<std::uint32_t>(), bulletSize = header.get<std::uint32_t>();
    if (realSize != sizeof(Real) || bulletSize != sizeof(btScalar))
      throw CheckpointError(where + " was written by a build with other number types (Real of " +
                            std::to_string(realSize) + " bytes)");
    savedScene = header.getString();
    savedParameters = header.getString();
    payloadSize = header.get<std::uint64_t>();
    hash = header.get<std::uint64_t>();
  } catch (const CheckpointError& e) {
    if (std::string(e.what()).starts_with(where)) throw;
    throw CheckpointError(where + " is corrupt (truncated header)");
  }
  if (savedScene != scene) throw CheckpointError(where + " belongs to scene " + savedScene + ", not " + scene);
  const std::size_t payloadStart = sizeof(kMagic) + header.offset();
  if (bytes.size() - payloadStart != payloadSize)
    throw CheckpointError(where + " is truncated or corrupt (" + std::to_string(bytes.size() - payloadStart) +
                          " payload bytes, " + std::to_string(payloadSize) + " expected)");
  auto payload = std::make_shared<const std::string>(bytes.substr(payloadStart));
  if (hashOf(*payload) != hash) throw CheckpointError(where + " is corrupt (hash mismatch)");
  if (savedParameters != parameters)
    throw CheckpointError("cannot resume with other physics flags: " + describeMismatch(savedParameters, parameters));
  return payload;
}

void putSimulationState(CheckpointWriter& out, const SimulationState& s) {
  out.put(s.time);
  out.put(s.steps);
  out.put(s.lastTimeStep);
  out.put(s.spilled);
  out.put(s.particleCount);
  out.put(s.nextId);
  out.put<std::uint64_t>(s.fields.size());
  for (const auto& field : s.fields) {
    out.putString(field.name);
    out.put(field.valueSize);
    out.putBytes(field.bytes);
  }
  out.putVector(s.bodyForces);
  out.putVector(s.bodyTorques);
  out.putVector(s.boundaryForces);
  out.put(s.boundaryForcesStep);
}

SimulationState getSimulationState(CheckpointReader& in) {
  SimulationState s;
  s.time = in.get<double>();
  s.steps = in.get<std::uint64_t>();
  s.lastTimeStep = in.get<Real>();
  s.spilled = in.get<std::uint64_t>();
  s.particleCount = in.get<std::uint64_t>();
  s.nextId = in.get<std::uint32_t>();
  const auto fields = in.get<std::uint64_t>();
  if (fields > 64) throw CheckpointError("the checkpoint is corrupt (" + std::to_string(fields) + " fluid fields)");
  for (std::uint64_t k = 0; k < fields; ++k) {
    SimulationState::Field field;
    field.name = in.getString();
    field.valueSize = in.get<std::uint64_t>();
    field.bytes = in.getBytes();
    s.fields.push_back(std::move(field));
  }
  s.bodyForces = in.getVector<Vec3>();
  s.bodyTorques = in.getVector<Vec3>();
  s.boundaryForces = in.getVector<Vec3>();
  s.boundaryForcesStep = in.get<std::uint64_t>();
  return s;
}

void putBodyStates(CheckpointWriter& out, const coupling::RigidBodyWorld& world) {
  out.put<std::uint64_t>(world.bodyCount());
  for (std::size_t b = 0; b < world.bodyCount(); ++b) out.put(world.state(b));
}

void restoreBodyStates(CheckpointReader& in, coupling::RigidBodyWorld& world) {
  const auto count = in.get<std::uint64_t>();
  if (count != world.bodyCount())
    throw CheckpointError("the checkpoint has " + std::to_string(count) + " bodies, the scene " +
                          std::to_string(world.bodyCount()));
  for (std::size_t b = 0; b < world.bodyCount(); ++b) world.restoreState(b, in.get<coupling::RigidBodyState>());
}

}  // namespace sph::scenes
