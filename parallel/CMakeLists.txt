# Threads for one replica: a gd::Executor on oneTBB (the engine itself has no threads).
add_library(graindrag_parallel STATIC tbb_executor.cpp)
target_include_directories(graindrag_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graindrag_parallel PUBLIC graindrag_engine PRIVATE TBB::tbb)
