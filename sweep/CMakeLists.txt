# The sweep manager: plans, runs (oneTBB), resumes and aggregates sweeps of replicas in a sweep directory,
# and the `graindrag sweep / status / aggregate` subcommands. Include as "sweep/<header>.hpp".
add_library(graindrag_sweep STATIC
  aggregate.cpp
  census.cpp
  jobs.cpp
  journal.cpp
  layout.cpp
  lock.cpp
  manifest.cpp
  monitor.cpp
  plan.cpp
  scheduler.cpp
  status.cpp
  sweep_commands.cpp
)
target_link_libraries(graindrag_sweep PUBLIC graindrag_store CLI11::CLI11 PRIVATE TBB::tbb fmt::fmt)
