# The sweep manager: plans, runs (oneTBB), resumes and aggregates sweeps of replicas in a sweep directory. Include as "sweep/<header>.hpp".
add_library(graindrag_sweep STATIC
  adopt.cpp
  aggregate.cpp
  census.cpp
  jobs.cpp
  journal.cpp
  layout.cpp
  lock.cpp
  manifest.cpp
  monitor.cpp
  plan.cpp
  result_read.cpp
  scheduler.cpp
  status.cpp
)
target_link_libraries(graindrag_sweep PUBLIC graindrag_store PRIVATE graindrag_parallel TBB::tbb fmt::fmt)
