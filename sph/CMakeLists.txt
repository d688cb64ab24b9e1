# The fluid core: std, Eigen and OpenMP only; never Bullet, never VTK.
add_library(sph
  src/ParticleStore.cpp
  src/UniformGrid.cpp
  src/NeighborList.cpp
  src/ZOrder.cpp
  src/StaticBoundary.cpp
  src/BoxSampling.cpp
  src/DynamicBoundary.cpp
  src/Simulation.cpp
  src/DivergenceFreeSolver.cpp
  src/BlowUpGuard.cpp
  src/FluidDiagnostics.cpp
  src/FluidSampler.cpp
  src/TriangleMesh.cpp
  src/ParameterChoice.cpp
  src/WallLaw.cpp
  src/StateDigest.cpp
)
target_include_directories(sph PUBLIC include PRIVATE src)
target_link_libraries(sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_features(sph PUBLIC cxx_std_20)
if(SPH_REAL_DOUBLE)
  target_compile_definitions(sph PUBLIC SPH_REAL_DOUBLE)
endif()
# The neighbour search's SIMD and scalar distance tests must round alike
# (identical lists): no fused multiply-add contraction in either.
set_source_files_properties(src/NeighborList.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
