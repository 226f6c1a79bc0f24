# Pure computation: no files, no configuration, no threads (TBB and HDF5 stay out).
add_library(graindrag_engine STATIC
  bed.cpp
  cell_list.cpp
  forces_reference.cpp
  forces_simd.cpp
  integrator.cpp
  integrator_simd.cpp
  lane_list.cpp
  neighbour_list.cpp
  particles.cpp
  search_simd.cpp
  shape.cpp
  sleep.cpp
  system.cpp
)
target_include_directories(graindrag_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graindrag_engine PRIVATE hwy::hwy Eigen3::Eigen)  # Eigen: the intruder geometry (shape.cpp)
