// The main of every scene executable: the scene is the catalog's entry named
// SPH_SCENE_NAME (set per executable by scenes/CMakeLists.txt).

#include "SceneApplication.hpp"
#include "SceneCatalog.hpp"

int main(int argc, char** argv) {
  auto scene = sph::scenes::makeScene(SPH_SCENE_NAME);
  return sph::scenes::runScene(*scene, argc, argv);
}
