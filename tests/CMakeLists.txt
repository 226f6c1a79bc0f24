include(GoogleTest)

# graindrag_test(name source... [LINK library...] [WHOLE]): a GoogleTest executable, its tests registered
# with ctest one by one, or, with WHOLE, as one ctest test (its tests share expensive fixtures in-process).
function(graindrag_test name)
  cmake_parse_arguments(T "WHOLE" "" "LINK" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE graindrag_replica_config ${T_LINK} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRAINDRAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GRAINDRAG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(T_WHOLE)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endfunction()

graindrag_test(test_collisions test_collisions.cpp)
graindrag_test(test_conservation test_conservation.cpp)
graindrag_test(test_sliding test_sliding.cpp)
graindrag_test(test_precision test_precision.cpp)
graindrag_test(test_rest test_rest.cpp)
graindrag_test(test_shapes test_shapes.cpp LINK Eigen3::Eigen)  # the brute-force distances
graindrag_test(test_neighbours test_neighbours.cpp)
graindrag_test(test_column test_column.cpp)
graindrag_test(test_intruder test_intruder.cpp)
graindrag_test(test_statistics test_statistics.cpp LINK graindrag_replica)
graindrag_test(test_config_schema test_config_schema.cpp LINK graindrag_config)
graindrag_test(test_config_files test_config_files.cpp LINK graindrag_config)
graindrag_test(test_config_sweep test_config_sweep.cpp LINK graindrag_config)
graindrag_test(test_io_h5 test_io_h5.cpp LINK graindrag_io HDF5::HDF5 ${HDF5_HL_LIBRARIES})
graindrag_test(test_kernels test_kernels.cpp)
graindrag_test(test_sleep test_sleep.cpp LINK graindrag_parallel)
graindrag_test(test_fit test_fit.cpp LINK graindrag_analysis)
graindrag_test(test_replica test_replica.cpp LINK graindrag_store graindrag_parallel WHOLE)
graindrag_test(test_shared_bed test_shared_bed.cpp LINK graindrag_store WHOLE)
graindrag_test(test_cli test_cli.cpp LINK graindrag_replica_config)
graindrag_test(test_keys test_keys.cpp LINK tomlplusplus::tomlplusplus)
add_dependencies(test_cli graindrag)
graindrag_test(test_lammps test_lammps.cpp LINK graindrag_store)
add_dependencies(test_lammps graindrag)
graindrag_test(test_io_atomic test_io_atomic.cpp LINK graindrag_io)
graindrag_test(test_io_compare test_io_compare.cpp LINK graindrag_io)
graindrag_test(test_io_snapshots test_io_snapshots.cpp LINK graindrag_io)

# The sweep manager (sweep/, docs/sweep.md). The plan in process; sweeps run by the binary, compared with one
# reference sweep (tests/sweep/small.toml on one thread) made afresh once per ctest run by the fixture
# sweep_reference.
graindrag_test(test_sweep_plan test_sweep_plan.cpp LINK graindrag_sweep)
set(GRAINDRAG_SWEEP_REFERENCE ${CMAKE_CURRENT_BINARY_DIR}/sweep-reference)
# The commit stamp of every result's provenance (io/commit.cmake), against git in a scratch repository.
add_test(NAME commit_stamp COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/io/commit.cmake
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/commit-stamp -P ${CMAKE_CURRENT_SOURCE_DIR}/commit_stamp_test.cmake)

add_test(NAME sweep_reference_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${GRAINDRAG_SWEEP_REFERENCE})
add_test(NAME sweep_reference COMMAND graindrag sweep ${PROJECT_SOURCE_DIR}/tests/sweep/small.toml
                                      --dir ${GRAINDRAG_SWEEP_REFERENCE} --threads 1)
set_tests_properties(sweep_reference_clean PROPERTIES FIXTURES_SETUP sweep_reference_clean)
set_tests_properties(sweep_reference PROPERTIES FIXTURES_SETUP sweep_reference FIXTURES_REQUIRED sweep_reference_clean)
foreach(name test_sweep_run test_sweep_kill)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE graindrag_sweep GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRAINDRAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRAINDRAG_BINARY_DIR="${PROJECT_BINARY_DIR}" GRAINDRAG_SWEEP_REFERENCE="${GRAINDRAG_SWEEP_REFERENCE}")
  add_dependencies(${name} graindrag)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PROPERTIES FIXTURES_REQUIRED sweep_reference)
endforeach()
# A real single-node Slurm cluster runs the sweep as a job array (needs root and the Debian packages
# slurmctld slurmd slurm-client munge, which scripts/setup.sh installs).
add_test(NAME sweep_slurm COMMAND sh ${PROJECT_SOURCE_DIR}/tests/sweep/slurm_test.sh $<TARGET_FILE:graindrag>
                                     ${GRAINDRAG_SWEEP_REFERENCE})
set_tests_properties(sweep_slurm PROPERTIES FIXTURES_REQUIRED sweep_reference TIMEOUT 600)
graindrag_test(test_threads test_threads.cpp LINK graindrag_parallel)
graindrag_test(test_next_step test_next_step.cpp LINK graindrag_parallel)

# The Python package (python/graindrag) against the reference sweep's files, with Debian's python3.
add_test(NAME python_package COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_python.py
                                     ${GRAINDRAG_SWEEP_REFERENCE} $<TARGET_FILE:graindrag>)
set_tests_properties(python_package PROPERTIES FIXTURES_REQUIRED sweep_reference)
# The presets' defaults are the setting the accuracy campaign chose (docs/accuracy.md).
add_test(NAME default_is_the_chosen_setting COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_default_setting.py
                                                    $<TARGET_FILE:graindrag>)
# The reproduction's scripts still draw every panel and write every claim from the committed table (into a
# scratch directory: the committed figures and report are left as they are).
add_test(NAME reproduction_scripts COMMAND sh -c "set -e; out=$(mktemp -d); \
  /usr/bin/python3 ${PROJECT_SOURCE_DIR}/results/paper/figures.py --out $out/figures; \
  /usr/bin/python3 ${PROJECT_SOURCE_DIR}/results/paper/claims.py --out $out/REPRODUCTION.md; \
  test -s $out/figures/fits.csv; grep -q '^| claim | figure' $out/REPRODUCTION.md; rm -rf $out")
set_tests_properties(reproduction_scripts PROPERTIES ENVIRONMENT "GRAINDRAG=$<TARGET_FILE:graindrag>")
