# One GoogleTest executable for the whole suite (tests/ mirrors the source folders), and
# the Google Benchmark executable ninatune_bench (tests/bench/).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE NINATUNE_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER NINATUNE_TEST_SOURCES EXCLUDE REGEX "/bench/")

# The exported C controller: the built `ninatune export --format c-controller`
# writes it at build time from the shipped gains, and the tests compile what it wrote. C is
# enabled here only (the product is C++; the export is C99). Directories under
# build/tests/c_controller/: `rig` and `arm` (symbol prefixes rig_, arm_, linked side by side
# into ninatune_tests), `nina` and `nina_arm` (the default names nina_*, for the compile test
# and the shared library driven from Python).
enable_language(C)
set(NINATUNE_C_CONTROLLER_DIR ${CMAKE_CURRENT_BINARY_DIR}/c_controller)
set(NINATUNE_ARM_SAMPLED_GAINS configs/gains/two_link_table2_sampled.yaml)
function(ninatune_export_c_controller dir gains)
  set(out ${NINATUNE_C_CONTROLLER_DIR}/${dir})
  add_custom_command(
    OUTPUT ${out}/ninatune_controller.h ${out}/ninatune_controller.c
    COMMAND $<TARGET_FILE:ninatune> export --gains ${gains} --format c-controller --out ${out} ${ARGN}
    DEPENDS ninatune ${PROJECT_SOURCE_DIR}/${gains}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "ninatune export --format c-controller ${gains} -> ${dir}/"
    VERBATIM)
endfunction()
ninatune_export_c_controller(rig configs/gains/rig_tuned.yaml --gear-ratio 50 --symbol-prefix rig)
# The two-joint test gains carry no stability block (only `tune` writes one; the file says
# why), so their export is forced: these exports test equality, not the gains.
ninatune_export_c_controller(arm ${NINATUNE_ARM_SAMPLED_GAINS} --gear-ratio 1,1 --symbol-prefix arm --force)
ninatune_export_c_controller(nina configs/gains/rig_tuned.yaml --gear-ratio 50)
ninatune_export_c_controller(nina_arm ${NINATUNE_ARM_SAMPLED_GAINS} --gear-ratio 1,1 --force)
set(NINATUNE_C_FLAGS -std=c99 -Wall -Wextra -Werror -pedantic)

add_library(ninatune_c_controllers STATIC
  ${NINATUNE_C_CONTROLLER_DIR}/rig/ninatune_controller.c
  ${NINATUNE_C_CONTROLLER_DIR}/arm/ninatune_controller.c)
target_compile_options(ninatune_c_controllers PRIVATE ${NINATUNE_C_FLAGS})
target_include_directories(ninatune_c_controllers INTERFACE ${NINATUNE_C_CONTROLLER_DIR})
target_link_libraries(ninatune_c_controllers PUBLIC m)

# The rig controller with the default names as a shared library, for ctypes.
add_library(ninatune_rig_controller SHARED ${NINATUNE_C_CONTROLLER_DIR}/nina/ninatune_controller.c)
target_compile_options(ninatune_rig_controller PRIVATE ${NINATUNE_C_FLAGS})
target_link_libraries(ninatune_rig_controller PRIVATE m)
# Generated for the compile test (it compiles them itself, with gcc and clang).
add_custom_target(ninatune_c_controller_sources ALL DEPENDS
  ${NINATUNE_C_CONTROLLER_DIR}/nina_arm/ninatune_controller.c)

add_executable(ninatune_tests ${NINATUNE_TEST_SOURCES})
target_link_libraries(ninatune_tests PRIVATE
  ninatune::identification ninatune::tuners ninatune::io ninatune::metrics ninatune::simulation
  Ceres::ceres ninatune_c_controllers
  GTest::gtest GTest::gtest_main ninatune_warnings)
target_compile_definitions(ninatune_tests PRIVATE
  NINATUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NINATUNE_BINARY="$<TARGET_FILE:ninatune>")
add_dependencies(ninatune_tests ninatune)
gtest_discover_tests(ninatune_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "NINATUNE_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared")

# The generated C compiles as strict C99 under gcc and clang, and runs clean under ASan and
# UBSan; the shared library, driven from Python's ctypes over a simulated trace's own columns,
# returns the trace's motor_1.tau at every sample.
add_test(NAME CControllerCompiles
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tuners/c_controller_compile_test.sh
          ${NINATUNE_C_CONTROLLER_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tuners/c_controller_driver.c
          ${CMAKE_CURRENT_BINARY_DIR}/c_controller_compile)
add_test(NAME CControllerCtypesReplaysTrace
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tuners/c_controller_ctypes_test.py
          --lib $<TARGET_FILE:ninatune_rig_controller> --ninatune $<TARGET_FILE:ninatune>
          --work ${CMAKE_CURRENT_BINARY_DIR}/c_controller_ctypes
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

if(NINATUNE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
  file(GLOB NINATUNE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  add_executable(ninatune_bench ${NINATUNE_BENCH_SOURCES})
  target_link_libraries(ninatune_bench PRIVATE
    ninatune::identification ninatune::tuners ninatune::io ninatune::simulation
    ninatune_c_controllers benchmark::benchmark ninatune_warnings)
  target_compile_definitions(ninatune_bench PRIVATE NINATUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
