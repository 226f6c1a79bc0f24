include(GoogleTest)

# graindrag_test(name source... [LINK library...]): a GoogleTest executable, its tests registered with ctest.
function(graindrag_test name)
  cmake_parse_arguments(T "" "" "LINK" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE graindrag_engine ${T_LINK} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRAINDRAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GRAINDRAG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

graindrag_test(test_collisions test_collisions.cpp)
graindrag_test(test_conservation test_conservation.cpp)
graindrag_test(test_sliding test_sliding.cpp)
graindrag_test(test_rest test_rest.cpp)
graindrag_test(test_shapes test_shapes.cpp)
graindrag_test(test_neighbours test_neighbours.cpp)
graindrag_test(test_column test_column.cpp)
graindrag_test(test_intruder test_intruder.cpp)
