# The experiment of one replica: bed, settling, drag, measurements. Pure computation, like the engine.
add_library(graindrag_replica STATIC
  observables.cpp
  replica.cpp
  spec.cpp
  statistics.cpp
  surface.cpp
)
target_include_directories(graindrag_replica PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graindrag_replica PUBLIC graindrag_engine)

# Its configuration boundary: the declared keys and their translation into a ReplicaSpec.
add_library(graindrag_replica_config STATIC keys.cpp schema.cpp)
target_link_libraries(graindrag_replica_config PUBLIC graindrag_replica graindrag_config)
