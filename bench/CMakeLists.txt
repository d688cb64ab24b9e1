# Google Benchmark micro-benchmarks (SPH_BUILD_BENCHMARKS=ON); `tools/dev
# bench-micro` configures build-bench/, builds and runs sph_bench.
add_executable(sph_bench SphBenchmarks.cpp)
target_link_libraries(sph_bench PRIVATE scene_common coupling benchmark::benchmark)

# Digest of a fixed short run (positions, velocities, densities by particle
# id), to check that an optimisation leaves the results bitwise unchanged.
add_executable(sph_state_digest StateDigest.cpp)
target_link_libraries(sph_state_digest PRIVATE scene_common)

set_target_properties(sph_bench sph_state_digest PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
