# Analysis of results tables (fits for the paper's figures and the reproduction report). No engine, no files.
add_library(graindrag_analysis STATIC fit.cpp table.cpp)
target_include_directories(graindrag_analysis PUBLIC ${PROJECT_SOURCE_DIR})
# Eigen only inside fit.cpp: the interface (fit.hpp) is std types.
target_link_libraries(graindrag_analysis PRIVATE Eigen3::Eigen)
