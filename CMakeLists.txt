cmake_minimum_required(VERSION 3.25)
project(graindrag VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# No fused multiply-add unless a kernel asks for one: the scalar reference and every SIMD width then perform
# the same IEEE operations and give the same bits (docs/performance.md, "Determinism").
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(benchmark REQUIRED)
find_package(GTest REQUIRED)
find_package(hwy REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

enable_testing()

add_subdirectory(engine)
add_subdirectory(parallel)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(replica)
add_subdirectory(store)
add_subdirectory(sweep)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(studies)
add_subdirectory(tests)
add_subdirectory(bench)
