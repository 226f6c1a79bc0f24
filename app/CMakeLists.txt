# The command line: the only place that turns errors into exit statuses and prints for people.
add_executable(graindrag main.cpp fit_command.cpp lammps_command.cpp plot_command.cpp presets_command.cpp progress.cpp replica_commands.cpp sweep_commands.cpp)
target_link_libraries(graindrag PRIVATE graindrag_analysis graindrag_store graindrag_sweep graindrag_parallel CLI11::CLI11 TBB::tbb fmt::fmt)
set_target_properties(graindrag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(graindrag PRIVATE GRAINDRAG_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python"
                                             GRAINDRAG_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
