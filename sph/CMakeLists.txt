# The fluid core: std, Eigen, OpenMP and (optional) MPI only; never Bullet, never VTK.
add_library(sph
  src/ParticleStore.cpp
  src/UniformGrid.cpp
  src/NeighborList.cpp
  src/Neighborhood.cpp
  src/ZOrder.cpp
  src/HydrostaticEstimate.cpp
  src/BoxSampling.cpp
  src/ContinuityDensity.cpp
  src/Simulation.cpp
  src/StepPipeline.cpp
  src/BlowUpGuard.cpp
  src/FluidDiagnostics.cpp
  src/FluidSampler.cpp
  src/TriangleMesh.cpp
  src/ParameterChoice.cpp
  src/StateDigest.cpp
  src/forces/FluidPairSums.cpp
  src/boundary/StaticBoundary.cpp
  src/boundary/DynamicBoundary.cpp
  src/boundary/WallLaw.cpp
  src/boundary/BoundaryAkinci2012.cpp
  src/boundary/BoundaryAdami2012.cpp
  src/boundary/BoundaryModel.cpp
  src/solvers/SolverRegistry.cpp
  src/solvers/WeaklyCompressibleSph.cpp
  src/solvers/DivergenceFreeSph.cpp
)
target_include_directories(sph PUBLIC include PRIVATE src)
target_link_libraries(sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_features(sph PUBLIC cxx_std_20)
if(SPH_WITH_MPI)
  target_sources(sph PRIVATE src/parallel/SlabDecomposition.cpp)
  target_link_libraries(sph PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sph PUBLIC SPH_WITH_MPI=1)
endif()
if(SPH_REAL_DOUBLE)
  target_compile_definitions(sph PUBLIC SPH_REAL_DOUBLE)
endif()
# The neighbour search's SIMD and scalar distance tests must round alike
# (identical lists): no fused multiply-add contraction in either.
set_source_files_properties(src/NeighborList.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The same for the vectorised pair sums, which must round as the scalar loops do.
set_source_files_properties(src/forces/FluidPairSums.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
