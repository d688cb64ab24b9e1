// The SPHERIC Test 2 probes and the comparison with the MARIN measurements
// (Kleefsman et al. 2005, scenes/reference/spheric-test2-kleefsman2005).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "DamBreakOnObstacle.hpp"
#include "ReferenceData.hpp"
#include "SceneRunner.hpp"

namespace sph::scenes {

namespace {

/// Running mean over `window` seconds (centred) of column `column`.
std::vector<double> runningMean(const std::vector<std::vector<double>>& rows, std::size_t column, double window) {
  std::vector<double> mean(rows.size(), 0.0);
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double t = rows[k][0];
    while (hi < rows.size() && rows[hi][0] <= t + 0.5 * window) sum += rows[hi++][column];
    while (rows[lo][0] < t - 0.5 * window) sum -= rows[lo++][column];
    mean[k] = sum / double(hi - lo);
  }
  return mean;
}

struct Impact {
  std::optional<double> firstTime;  ///< first time the running mean exceeds 1000 Pa [s]
  double peak = 0;                  ///< [Pa]
  double peakTime = 0;              ///< [s]
  std::optional<double> plateau;    ///< mean over 0.6-1.2 s [Pa] (the run reached 1.2 s)
};

constexpr double kPlateauFrom = 0.6, kPlateauTo = 1.2;

Impact impactOf(const std::vector<std::vector<double>>& rows, std::size_t column) {
  Impact impact;
  const auto mean = runningMean(rows, column, 5e-3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!impact.firstTime && mean[k] > 1000.0) impact.firstTime = rows[k][0];
    if (mean[k] > impact.peak) {
      impact.peak = mean[k];
      impact.peakTime = rows[k][0];
    }
  }
  double sum = 0;
  std::size_t n = 0;
  for (const auto& row : rows)
    if (row[0] >= kPlateauFrom && row[0] <= kPlateauTo) {
      sum += row[column];
      ++n;
    }
  if (n > 0 && rows.back()[0] >= kPlateauTo) impact.plateau = sum / double(n);
  return impact;
}

std::optional<double> heightError(const std::vector<std::vector<double>>& experiment, std::size_t dataColumn,
                                  const SceneReport& report, std::size_t probeColumn) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& row : experiment) {
    if (row[0] > 2.0) break;
    const auto simulated = interpolateAt(report.probeRows, probeColumn, row[0]);
    if (!simulated) continue;
    sum += (*simulated - row[dataColumn]) * (*simulated - row[dataColumn]);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return std::sqrt(sum / double(n));
}

nlohmann::json impactJson(const Impact& simulated, const Impact& measured) {
  nlohmann::json p1;
  p1["measured_first_impact_s"] = measured.firstTime ? nlohmann::json(*measured.firstTime) : nlohmann::json();
  p1["simulated_first_impact_s"] = simulated.firstTime ? nlohmann::json(*simulated.firstTime) : nlohmann::json();
  p1["measured_peak_pa"] = measured.peak;
  p1["measured_peak_time_s"] = measured.peakTime;
  p1["simulated_peak_pa"] = simulated.peak;
  p1["simulated_peak_time_s"] = simulated.peakTime;
  p1["peak_error"] = measured.peak > 0 ? simulated.peak / measured.peak - 1 : 0.0;
  if (measured.firstTime && simulated.firstTime) p1["impact_time_error_s"] = *simulated.firstTime - *measured.firstTime;
  if (measured.plateau && simulated.plateau) {
    p1["measured_plateau_0.6_1.2s_pa"] = *measured.plateau;
    p1["simulated_plateau_0.6_1.2s_pa"] = *simulated.plateau;
    p1["plateau_error"] = *simulated.plateau / *measured.plateau - 1;
  }
  return p1;
}

std::string summaryLine(const nlohmann::json& validation) {
  char range[48];
  std::snprintf(range, sizeof(range), "height RMS (0-%.3g s):", validation.value("height_rms_range_s", 2.0));
  std::string line = range;
  if (validation.contains("height_rms_error_0_2s"))
    for (const auto& [name, value] : validation["height_rms_error_0_2s"].items()) {
      char text[48];
      std::snprintf(text, sizeof(text), " %s %.3f m", name.c_str(), value.get<double>());
      line += text;
    }
  for (const char* name : {"P1", "P1_patch"}) {
    if (!validation.contains(name)) continue;
    const auto& v = validation[name];
    char impact[32] = "none", plateau[48] = "";
    if (!v["simulated_first_impact_s"].is_null())
      std::snprintf(impact, sizeof(impact), "%.3f", v["simulated_first_impact_s"].get<double>());
    if (v.contains("simulated_plateau_0.6_1.2s_pa"))
      std::snprintf(plateau, sizeof(plateau), ", plateau %.0f Pa (%.0f)",
                    v["simulated_plateau_0.6_1.2s_pa"].get<double>(), v["measured_plateau_0.6_1.2s_pa"].get<double>());
    char text[200];
    std::snprintf(text, sizeof(text), "; %s peak %.0f Pa (measured %.0f), first impact %s s (%.3f)%s", name,
                  v["simulated_peak_pa"].get<double>(), v["measured_peak_pa"].get<double>(), impact,
                  v["measured_first_impact_s"].get<double>(), plateau);
    line += text;
  }
  return validation.contains("P1") ? line : line + "; P1 n/a";
}

}  // namespace

std::vector<ProbePoint> spheric2Probes() {
  using K = ProbePoint::Kind;
  std::vector<ProbePoint> probes = {{"H1", K::Height, Vec3(0.496, 0.5, 0)},
                                    {"H2", K::Height, Vec3(0.992, 0.5, 0)},
                                    {"H3", K::Height, Vec3(1.488, 0.5, 0)},
                                    {"H4", K::Height, Vec3(2.638, 0.5, 0)}};
  const Real front = Real(0.8245), top = Real(0.161), y = Real(0.471);
  const Real heights[] = {Real(0.021), Real(0.061), Real(0.101), Real(0.141)};
  for (int k = 0; k < 4; ++k)
    probes.push_back({"P" + std::to_string(k + 1), K::Pressure, Vec3(front, y, heights[k]), Vec3::UnitX()});
  for (int k = 0; k < 4; ++k)
    probes.push_back({"P" + std::to_string(k + 5), K::Pressure, Vec3(front - heights[k], y, top), Vec3::UnitZ()});
  return probes;
}

std::vector<ProbePoint> readProbeFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--probes: cannot read '" + path.string() + "'");
  std::string line;
  std::getline(in, line);
  if (line.rfind("name,kind,x,y,z", 0) != 0)
    throw std::invalid_argument("--probes: '" + path.string() + "' must start with the header name,kind,x,y,z");
  std::vector<ProbePoint> probes;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::stringstream fields(line);
    std::vector<std::string> field;
    for (std::string f; std::getline(fields, f, ',');) field.push_back(f);
    if (!line.empty() && line.back() == ',') field.emplace_back();
    const std::string where = "--probes: line " + std::to_string(number) + ": ";
    if (field.size() != 5)
      throw std::invalid_argument(where + "has " + std::to_string(field.size()) +
                                  " fields, expected 5 (name,kind,x,y,z)");
    const std::string &name = field[0], &kind = field[1], &x = field[2], &y = field[3], &z = field[4];
    ProbePoint probe;
    probe.name = name;
    if (kind == "height")
      probe.kind = ProbePoint::Kind::Height;
    else if (kind == "pressure")
      probe.kind = ProbePoint::Kind::Pressure;
    else
      throw std::invalid_argument(where + "kind must be height or pressure");
    if (z.empty() && probe.kind == ProbePoint::Kind::Pressure)
      throw std::invalid_argument(where + "a pressure probe needs z");
    try {
      probe.position = Vec3(Real(std::stod(x)), Real(std::stod(y)), Real(z.empty() ? 0.0 : std::stod(z)));
    } catch (const std::exception&) {
      throw std::invalid_argument(where + "x, y, z must be numbers");
    }
    if (name.empty()) throw std::invalid_argument(where + "empty name");
    for (const ProbePoint& other : probes)
      if (other.name == name) throw std::invalid_argument(where + "probe name '" + name + "' given twice");
    probes.push_back(probe);
  }
  if (probes.empty()) throw std::invalid_argument("--probes: '" + path.string() + "' lists no probe");
  return probes;
}

void requireProbesInside(const std::vector<ProbePoint>& probes, const Aabb& tank) {
  for (const ProbePoint& probe : probes) {
    const Vec3& p = probe.position;
    const bool pressure = probe.kind == ProbePoint::Kind::Pressure;
    const bool inside = p.x() >= tank.lower.x() && p.x() <= tank.upper.x() && p.y() >= tank.lower.y() &&
                        p.y() <= tank.upper.y() && (!pressure || (p.z() >= tank.lower.z() && p.z() <= tank.upper.z()));
    if (!inside) {
      char where[160];
      std::snprintf(where, sizeof where, "(%g, %g, %g) lies outside the tank [0, %g] x [0, %g] x [0, %g] m",
                    double(p.x()), double(p.y()), double(p.z()), double(tank.upper.x()), double(tank.upper.y()),
                    double(tank.upper.z()));
      throw std::invalid_argument("--probes: probe '" + probe.name + "' at " + where);
    }
  }
}

SceneValidation compareWithKleefsman2005(const std::vector<ProbePoint>& probes, const SceneReport& report) {
  SceneValidation v;
  const std::string file = "spheric-test2-kleefsman2005/spheric_test2_exp.csv";
  v.json["reference"] = file;
  const auto experiment = readCsvNumbers(referenceDataPath(file));
  // Data columns: time, P1..P8 (1..8), H1..H4 (9..12). The README shows that
  // the columns labelled H1 and H3 belong to the probes at x = 1.488 and
  // x = 0.496 (arrival times): our H1 (x = 0.496) is compared with column
  // "H3" and our H3 (x = 1.488) with column "H1".
  const std::map<std::string, std::size_t> dataColumn = {{"H1", 11}, {"H2", 10}, {"H3", 9}, {"H4", 12}};
  v.json["h1_h3_columns_swapped"] = true;
  // The heights compare over 0-2 s, or to the end of a shorter run.
  v.json["height_rms_range_s"] = std::min(2.0, report.probeRows.empty() ? 0.0 : report.probeRows.back()[0]);
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const auto found = dataColumn.find(probes[p].name);
    if (found == dataColumn.end() || probes[p].kind != ProbePoint::Kind::Height) continue;
    if (const auto rms = heightError(experiment, found->second, report, p + 1))
      v.json["height_rms_error_0_2s"][probes[p].name] = *rms;
  }
  const Impact measuredP1 = impactOf(experiment, 1);
  std::size_t patchColumn = probes.size() + 1;  // the patch readings follow the probes' columns
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const bool patch = probes[p].kind == ProbePoint::Kind::Pressure && !probes[p].faceNormal.isZero();
    if (probes[p].name == "P1") {
      v.json["P1"] = impactJson(impactOf(report.probeRows, p + 1), measuredP1);
      if (patch) v.json["P1_patch"] = impactJson(impactOf(report.probeRows, patchColumn), measuredP1);
    }
    if (patch) ++patchColumn;
  }
  v.lines.push_back(summaryLine(v.json));
  return v;
}

}  // namespace sph::scenes
