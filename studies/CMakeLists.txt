# Measurement programs behind the choices in docs/ (not part of the test suite).
add_executable(study_settle_rest settle_rest.cpp)
target_link_libraries(study_settle_rest PRIVATE graindrag_replica_config)
add_executable(study_stability stability.cpp)
target_link_libraries(study_stability PRIVATE graindrag_replica_config)
