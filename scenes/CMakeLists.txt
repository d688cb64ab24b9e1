# Scene builders shared by the executables, the tests and the benchmarks.
add_library(scene_common
  common/BodyOutput.cpp
  common/Checkpoint.cpp
  common/DamBreak.cpp
  common/DamBreakOnObstacle.cpp
  common/FloatingBox.cpp
  common/HydrostaticTank.cpp
  common/ParameterFlags.cpp
  common/SceneCommandLine.cpp
  common/SceneRunner.cpp
)
# Reference data copied into the repository, with its citations.
target_compile_definitions(scene_common PRIVATE SPH_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
target_include_directories(scene_common PUBLIC common)
target_link_libraries(scene_common PUBLIC sph coupling output CLI11::CLI11 nlohmann_json::nlohmann_json)

# One executable per scene, listed explicitly.
if(SPH_BUILD_SCENES)
  foreach(scene hydrostatic-tank dam-break dam-break-on-obstacle floating-box)
    add_executable(${scene} ${scene}/main.cpp)
    target_link_libraries(${scene} PRIVATE scene_common)
    sph_trap_fp_exceptions(${scene})
    set_target_properties(${scene} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/scenes)
  endforeach()
endif()
