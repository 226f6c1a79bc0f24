# The edge where results leave the program: HDF5 files, atomic writes, provenance, ParaView snapshots.
add_library(graindrag_io STATIC
  atomic.cpp
  compare.cpp
  h5.cpp
  h5_attributes.cpp
  h5_detail.cpp
  provenance.cpp
  snapshots.cpp
)
target_include_directories(graindrag_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graindrag_io PRIVATE HDF5::HDF5 fmt::fmt)

# The commit is read when CMake configures, so a stale build reports the commit it was configured at.
find_package(Git QUIET)
set(GRAINDRAG_COMMIT unknown)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE commit
                  RESULT_VARIABLE failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT failed)
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE changes ERROR_QUIET)
    set(GRAINDRAG_COMMIT ${commit})
    if(changes)
      string(APPEND GRAINDRAG_COMMIT -dirty)
    endif()
  endif()
endif()
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRAINDRAG_VERSION=\"${PROJECT_VERSION}\";GRAINDRAG_COMMIT=\"${GRAINDRAG_COMMIT}\"")
