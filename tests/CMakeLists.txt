# One GoogleTest executable for the whole suite (tests/ mirrors the source folders), and
# the Google Benchmark executable ninatune_bench (tests/bench/).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE NINATUNE_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER NINATUNE_TEST_SOURCES EXCLUDE REGEX "/bench/")

add_executable(ninatune_tests ${NINATUNE_TEST_SOURCES})
target_link_libraries(ninatune_tests PRIVATE
  ninatune::identification ninatune::tuners ninatune::io ninatune::metrics ninatune::simulation
  Ceres::ceres
  GTest::gtest GTest::gtest_main ninatune_warnings)
target_compile_definitions(ninatune_tests PRIVATE
  NINATUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NINATUNE_BINARY="$<TARGET_FILE:ninatune>")
add_dependencies(ninatune_tests ninatune)
gtest_discover_tests(ninatune_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "NINATUNE_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared")

if(NINATUNE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
  file(GLOB NINATUNE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  add_executable(ninatune_bench ${NINATUNE_BENCH_SOURCES})
  target_link_libraries(ninatune_bench PRIVATE
    ninatune::identification ninatune::tuners ninatune::io ninatune::simulation
    benchmark::benchmark ninatune_warnings)
  target_compile_definitions(ninatune_bench PRIVATE NINATUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
