# What goes into files: settled beds, checkpoints, replica results (through io/).
add_library(graindrag_store STATIC
  bed_file.cpp
  checkpoint_file.cpp
  contents_check.cpp
  frame_file.cpp
  lammps_bed.cpp
  lammps_data.cpp
  lammps_deck.cpp
  particles_io.cpp
  replica_file.cpp
  settle_io.cpp
)
target_include_directories(graindrag_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graindrag_store PUBLIC graindrag_replica_config graindrag_io)
