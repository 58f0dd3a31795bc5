# libFuzzer targets for the input loaders: rig_log_fuzzer, yaml_loaders_fuzzer,
# experiment_spec_fuzzer, scenario_fuzzer, tuning_problem_fuzzer, export_input_fuzzer. Added by the top-level CMakeLists.txt when NINATUNE_BUILD_FUZZERS is
# ON (independently of NINATUNE_BUILD_TESTS). clang only: libFuzzer is part of clang's
# compiler-rt (Debian: libclang-rt-14-dev). scripts/fuzz.sh configures, builds and runs them.
#
# Coverage instrumentation has to reach the loaders, not only the fuzzer's own file, so the
# ninatune libraries are compiled with -fsanitize=fuzzer-no-link,address,undefined: the flags
# are appended to ninatune_warnings, the interface target every ninatune library and the
# ninatune executable link privately (a fuzzing build tree is a fuzzing build tree).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "NINATUNE_BUILD_FUZZERS needs clang (found ${CMAKE_CXX_COMPILER_ID}); "
                  "the fuzz targets are not built. Configure with CXX=clang++.")
  return()
endif()

set(NINATUNE_FUZZ_SANITIZERS address,undefined)
target_compile_options(ninatune_warnings INTERFACE
  -fsanitize=fuzzer-no-link,${NINATUNE_FUZZ_SANITIZERS}
  -fno-omit-frame-pointer -fno-sanitize-recover=all)
target_link_options(ninatune_warnings INTERFACE -fsanitize=${NINATUNE_FUZZ_SANITIZERS})

foreach(fuzzer rig_log yaml_loaders experiment_spec scenario tuning_problem export_input)
  add_executable(${fuzzer}_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/${fuzzer}_fuzzer.cc)
  target_link_libraries(${fuzzer}_fuzzer PRIVATE
    ninatune::identification ninatune::tuners ninatune::io ninatune_warnings)
  target_compile_options(${fuzzer}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${fuzzer}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${fuzzer}_fuzzer PRIVATE NINATUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

add_custom_target(ninatune_fuzzers DEPENDS rig_log_fuzzer yaml_loaders_fuzzer experiment_spec_fuzzer
  scenario_fuzzer tuning_problem_fuzzer export_input_fuzzer)
