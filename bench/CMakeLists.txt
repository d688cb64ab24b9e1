# Google Benchmark micro-benchmarks (SPH_BUILD_BENCHMARKS=ON); `tools/dev
# bench-micro` configures build-bench/, builds and runs sph_bench.
add_executable(sph_bench SphBenchmarks.cpp)
target_link_libraries(sph_bench PRIVATE scene_common coupling benchmark::benchmark)
set_target_properties(sph_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
