# Google Benchmark suites (bench/run.sh runs them in Release and writes results/bench/). The scenes are
# settled by the engine once and cached in this build directory.
add_library(graindrag_bench_scene STATIC scene.cpp)
target_link_libraries(graindrag_bench_scene PUBLIC graindrag_engine PRIVATE graindrag_replica_config)
target_compile_definitions(graindrag_bench_scene PRIVATE GRAINDRAG_BENCH_CACHE="${CMAKE_CURRENT_BINARY_DIR}/beds")

add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE graindrag_bench_scene graindrag_parallel benchmark::benchmark)

add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE graindrag_bench_scene graindrag_parallel benchmark::benchmark)
