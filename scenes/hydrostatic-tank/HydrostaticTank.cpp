#include "HydrostaticTank.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "LayoutTools.hpp"
#include "SceneInstance.hpp"
#include "sph/BoxSampling.hpp"

namespace sph::scenes {

// Still water has no flow to spoil, so WCSPH damps hard: alpha = 1 settles
// the column's acoustic waves in ~0.3 s (0.1 leaves +-7 % pressure
// oscillations after 1.5 s at dx = 0.02 m). DFSPH has no acoustic waves;
// there alpha = 1 makes the wall friction carry 2-10 % of the weight, so 0.1.
HydrostaticTankScene::HydrostaticTankScene()
    : Scene({"hydrostatic-tank",
             "still water in an open tank; compares the floor load with rho0 g H and reports the density error.",
             "the hydrostatic pressure rho0 g (H - z)"},
            {.particleSpacing = 0.02,
             .endTime = 1.5,
             .fps = 20,
             .alpha = 1.0,
             .incompressibleAlpha = 0.1,
             .planar = true}) {}

void HydrostaticTankScene::declare(SettingVisitor& v) {
  v.number(depth, {"--depth", "m", "water depth, rounded to whole layers of dx"}, kPositive);
  v.number(width, {"--width", "m", "inner width of the square tank (2D: its length along x)"}, kPositive);
}

SceneLayout HydrostaticTankScene::layout(const RunSettings& run) {
  if (run.particleSpacing > depth / 4 || run.particleSpacing > width / 4)
    throw std::invalid_argument("--dx " + std::to_string(run.particleSpacing) +
                                " is too coarse: it must be at most depth/4 and width/4");
  const Real dx = Real(run.particleSpacing);
  const Real depthOfWater = Real(particlesAcross(Real(depth), dx)) * dx;
  const Real side = Real(particlesAcross(Real(width), dx)) * dx;
  const Real tankHeight = depthOfWater + std::max(Real(4) * dx, Real(0.25) * depthOfWater);
  const int dimensions = run.dimensions;
  m_inner = sectionIn2D(Aabb{Vec3::Zero(), Vec3(side, side, tankHeight)}, dimensions);
  m_depth = depthOfWater;
  m_averagingWindow = std::min(0.25, 0.5 * run.endTime);
  SceneLayout layout;
  layout.tank = m_inner;
  layout.fluid = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(side, side, depthOfWater)}, dx, dimensions);
  layout.walls.addObject(sampleTankWalls(m_inner, dx, dimensions, run.wallLayers()));
  layout.height = depthOfWater;
  layout.wallViscosity = -1;     // the fluid's: still water, the walls damp it too
  layout.headroom = tankHeight;  // a still tank's particle never flies higher
  layout.openTop = false;
  // The energy guard watches every kernel: since the summation density is
  // divided by the kernel's lattice sum (kernels/LatticeSum.hpp), Wendland C2
  // and poly6 no longer start compressed (3.4 %, 1 %), whose expansion had
  // raised the potential energy by 5 % within 12 steps (Wendland, dx 0.04 m).
  return layout;
}

}  // namespace sph::scenes
