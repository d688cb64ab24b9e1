#pragma once
/// Every scene, by name. Each entry gets an executable of its name
/// (scenes/CMakeLists.txt reads the names from SceneCatalog.cpp).

#include <memory>
#include <span>
#include <string_view>

#include "Scene.hpp"

namespace sph::scenes {

struct SceneEntry {
  std::string_view name;
  std::unique_ptr<Scene> (*make)();
};

std::span<const SceneEntry> sceneCatalog();
/// nullptr for an unknown name.
std::unique_ptr<Scene> makeScene(std::string_view name);

}  // namespace sph::scenes
