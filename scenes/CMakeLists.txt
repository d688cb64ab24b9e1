# The scene runner and the scene declarations, shared by the executables, the
# tests and the benchmarks.
add_library(scene_common
  runner/BodyOutput.cpp
  runner/Checkpoint.cpp
  runner/CommandLine.cpp
  runner/ReferenceData.cpp
  runner/RunSettings.cpp
  runner/RunSummary.cpp
  runner/Scene.cpp
  runner/SceneApplication.cpp
  runner/SceneInstance.cpp
  runner/SceneRunner.cpp
  runner/Settings.cpp
  SceneCatalog.cpp
  hydrostatic-tank/HydrostaticTank.cpp
  dam-break/DamBreak.cpp
  dam-break-on-obstacle/DamBreakOnObstacle.cpp
  dam-break-on-obstacle/Kleefsman2005.cpp
  floating-box/FloatingBox.cpp
)
# Reference data copied into the repository, with its citations.
target_compile_definitions(scene_common PRIVATE SPH_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
target_include_directories(scene_common PUBLIC . runner hydrostatic-tank dam-break dam-break-on-obstacle floating-box)
target_link_libraries(scene_common PUBLIC sph coupling output CLI11::CLI11 nlohmann_json::nlohmann_json)

# One executable per scene of the catalog, all from main.cpp: the names are
# read from SceneCatalog.cpp's lines {"name", &make<...>}.
file(STRINGS SceneCatalog.cpp catalog_lines REGEX "^ *\\{\"[a-z0-9-]+\", &make<")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS SceneCatalog.cpp)
set(SPH_SCENES "")
foreach(line IN LISTS catalog_lines)
  string(REGEX MATCH "\"([a-z0-9-]+)\"" _ "${line}")
  list(APPEND SPH_SCENES ${CMAKE_MATCH_1})
endforeach()
set(SPH_SCENES ${SPH_SCENES} PARENT_SCOPE)
if(SPH_BUILD_SCENES)
  foreach(scene IN LISTS SPH_SCENES)
    add_executable(${scene} main.cpp)
    target_compile_definitions(${scene} PRIVATE SPH_SCENE_NAME="${scene}")
    target_link_libraries(${scene} PRIVATE scene_common)
    sph_trap_fp_exceptions(${scene})
    set_target_properties(${scene} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/scenes)
  endforeach()
endif()
