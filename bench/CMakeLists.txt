# Google Benchmark suites (bench/run.sh runs them in Release and writes results/bench/). The scenes are
# settled by the engine once and cached in this build directory.
add_library(graindrag_bench_scene STATIC scene.cpp)
target_link_libraries(graindrag_bench_scene PUBLIC graindrag_engine PRIVATE graindrag_replica_config)
target_compile_definitions(graindrag_bench_scene PRIVATE GRAINDRAG_BENCH_CACHE="${CMAKE_CURRENT_BINARY_DIR}/beds")

add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE graindrag_bench_scene graindrag_parallel benchmark::benchmark)

add_executable(bench_kernels bench_kernels.cpp probe_float.cpp)
# The float probe is AVX-512 code throughout (the benchmark skips it on a CPU without); GCC's vector types
# as template arguments and its own intrinsics' headers warn spuriously.
set_source_files_properties(probe_float.cpp PROPERTIES COMPILE_OPTIONS
  "-mavx512f;-mavx512dq;-mavx512bw;-mavx512vl;-Wno-ignored-attributes;-Wno-maybe-uninitialized")
target_link_libraries(bench_kernels PRIVATE graindrag_bench_scene graindrag_parallel benchmark::benchmark)
