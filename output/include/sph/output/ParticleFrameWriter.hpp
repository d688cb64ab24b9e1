#pragma once
/// Writes particles as VTK XML PolyData (.vtp) for ParaView: one vertex per
/// particle, binary, zlib-compressed, written under a temporary name and
/// renamed (see AtomicFile.hpp), so a reader never sees half a file.
///
/// Fluid frames carry point data `velocity` [m/s] (3 components), `pressure`
/// [Pa], `density` [kg/m^3] and `id`; boundary files carry `object` (the index
/// of the wall set or obstacle each particle samples) and `volume` [m^3].

#include <filesystem>
#include <string>
#include <vector>

#include "sph/Simulation.hpp"

namespace sph::output {

/// Throws std::runtime_error naming the file if it cannot be written.
void writeFluidVtp(const std::filesystem::path& path, const Simulation& simulation);

/// A fluid frame split among processes: the index file (.pvtp) ParaView
/// opens as one dataset, naming `pieces` (one writeFluidVtp() file per
/// process, relative to the index's folder) and the arrays they carry.
void writeFluidPvtp(const std::filesystem::path& path, const std::vector<std::string>& pieces);

void writeBoundaryVtp(const std::filesystem::path& path, const StaticBoundary& boundary);

}  // namespace sph::output
