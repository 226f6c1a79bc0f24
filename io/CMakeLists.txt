# The edge where results leave the program: HDF5 files, atomic writes, provenance, ParaView snapshots.
add_library(graindrag_io STATIC
  atomic.cpp
  compare.cpp
  h5.cpp
  h5_attributes.cpp
  h5md.cpp
  h5_detail.cpp
  provenance.cpp
  snapshots.cpp
  xdmf.cpp
)
target_include_directories(graindrag_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graindrag_io PRIVATE HDF5::HDF5 ${HDF5_HL_LIBRARIES} fmt::fmt)  # HL: dimension scales

# The commit is read at every build (io/commit.cmake), so a result names the commit its binary was built
# from, not the one the build directory was configured at.
set(commit_source ${CMAKE_CURRENT_BINARY_DIR}/commit.cpp)
add_custom_target(graindrag_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${commit_source}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${commit_source}
  COMMENT "Reading the git commit")
target_sources(graindrag_io PRIVATE ${commit_source})
add_dependencies(graindrag_io graindrag_commit)
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS "GRAINDRAG_VERSION=\"${PROJECT_VERSION}\"")
