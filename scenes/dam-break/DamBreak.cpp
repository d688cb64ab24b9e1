#include "DamBreak.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "LayoutTools.hpp"
#include "ReferenceData.hpp"
#include "SceneInstance.hpp"
#include "SceneRunner.hpp"
#include "sph/BoxSampling.hpp"

namespace sph::scenes {

namespace {
constexpr double kGravity = 9.81;
}  // namespace

DamBreakScene::DamBreakScene()
    : Scene({"dam-break", "collapse of a water column on a dry floor, in a thin slice of tank.",
             "Martin & Moyce 1952, the surge front against time"},
            {.particleSpacing = 0.05715 / 20, .endTime = 0.3, .alpha = 0.1}) {}

void DamBreakScene::declare(SettingVisitor& v) {
  v.number(columnWidth, {"--column-width", "m", "water column width a"}, kPositive);
  v.number(columnHeight, {"--column-height", "m", "water column height (2a for the reference)"}, kPositive);
  v.number(tankLength, {"--tank-length", "m", "tank length along the flow"}, kPositive);
  v.number(tankWidth, {"--tank-width", "m", "tank width across the slice"}, kPositive);
}

SceneLayout DamBreakScene::layout(const RunSettings& run) {
  const Real dx = Real(run.particleSpacing);
  require(Real(columnWidth) >= 2 * dx, "--column-width must be at least 2 dx");
  require(Real(columnHeight) >= 2 * dx, "--column-height must be at least 2 dx");
  require(Real(tankWidth) >= dx, "--tank-width must be at least dx");
  require(Real(tankLength) > Real(columnWidth), "--tank-length must exceed the column width");
  m_a = Real(particlesAcross(Real(columnWidth), dx)) * dx;
  m_height = Real(particlesAcross(Real(columnHeight), dx)) * dx;
  const Real width = Real(particlesAcross(Real(tankWidth), dx)) * dx;
  const Real length = Real(particlesAcross(Real(tankLength), dx)) * dx;
  const Real tankHeight = Real(particlesAcross(Real(1.5) * m_height, dx)) * dx;
  m_inner = Aabb{Vec3::Zero(), Vec3(length, width, tankHeight)};
  m_frontBelow = Real(4) * dx;
  SceneLayout layout;
  layout.tank = m_inner;
  layout.fluid = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(m_a, width, m_height)}, dx);
  layout.walls.addObject(sampleTankWalls(m_inner, dx));
  // The slice's side walls stand for the symmetry of a 2-D flow: no wall law
  // on them (the floor and the end walls keep it).
  layout.walls.markFreeSlip([&](const Vec3& x) { return x.z() > 0 && (x.y() < 0 || x.y() > width); });
  layout.height = m_height;
  return layout;
}

ProbeSet DamBreakScene::probes(const SceneInstance&) const {
  const Real below = m_frontBelow;
  return ProbeSet{{"front_x"}, 1e-3, [below](const FluidSampler& sampler) {
                    return std::vector<double>{sampler.frontPosition(below).value_or(0.0)};
                  }};
}

SceneValidation DamBreakScene::validate(const SceneInstance&, const SceneReport& report) const {
  SceneValidation v;
  const auto reference = martinMoyceReference(m_a, m_height);
  if (!reference) {
    v.lines.push_back("no reference for this column shape");
    return v;
  }
  v.json["reference"] = reference->file;
  const auto error = frontError(report.probeRows, *reference, m_a);
  if (!error) {
    v.lines.push_back("the run is too short to reach the reference points");
    return v;
  }
  v.json["front_rms_error_Z"] = error->rms;
  v.json["front_points"] = error->points;
  char text[128];
  std::snprintf(text, sizeof(text), "front RMS error %.3f (Z = x/a, %zu points up to T = 3.4)", error->rms,
                error->points);
  v.lines.push_back(text);
  return v;
}

std::optional<DamBreakReference> martinMoyceReference(Real columnWidth, Real columnHeight) {
  if (std::abs(columnHeight / columnWidth - 2) > 0.05) return std::nullopt;  // n^2 = 2 only
  const bool small = std::abs(columnWidth - Real(0.028575)) < std::abs(columnWidth - Real(0.05715));
  DamBreakReference reference;
  reference.file = small ? "dambreak-2d-martin-moyce1952/martin_moyce1952_n2_2_a1.125in.csv"
                         : "dambreak-2d-martin-moyce1952/martin_moyce1952_n2_2_a2.25in.csv";
  reference.points = readCsvNumbers(referenceDataPath(reference.file));
  return reference;
}

std::optional<FrontError> frontError(const std::vector<std::vector<double>>& front, const DamBreakReference& reference,
                                     Real columnWidth, double maxT) {
  const double a = columnWidth;
  const double timeScale = std::sqrt(2 * kGravity / a);  // T = t sqrt(2g/a)
  double sum = 0;
  FrontError error;
  for (const auto& point : reference.points) {
    if (point[0] > maxT) continue;
    const auto x = interpolateAt(front, 1, point[0] / timeScale);
    if (!x) return std::nullopt;
    const double difference = *x / a - point[1];
    sum += difference * difference;
    ++error.points;
  }
  if (error.points == 0) return std::nullopt;
  error.rms = std::sqrt(sum / double(error.points));
  return error;
}

}  // namespace sph::scenes
