# ninatune: from rig logs to verified NINA adaptive-controller gains.
# Layers (DESIGN.md section 1), one target each, dependencies pointing one way:
#   ninatune::core -> models -> controllers -> simulation -> metrics -> io
#   -> (identification, tuners) -> the ninatune executable (src/app).
cmake_minimum_required(VERSION 3.25)
project(ninatune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NINATUNE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
set(NINATUNE_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined")
option(NINATUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NINATUNE_BUILD_BENCHMARKS "Build tests/bench (Google Benchmark)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# --- Dependencies: Debian 12 packages (scripts/setup.sh installs them) -------------------
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(SUNDIALS REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(Ceres REQUIRED)
# NLopt ships a C and a C++ config; the plain search picks the C one, which lacks StoGO/AGS.
find_package(NLopt REQUIRED CONFIG
             HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
# MPI is optional: the MPI executor (tuners/mpi_evaluator.h) is built when it is found; the
# single-process build does not need it.
find_package(MPI COMPONENTS CXX QUIET)
option(NINATUNE_MPI "Build the MPI executor (mpirun -np N ninatune tune|verify)" ${MPI_CXX_FOUND})
if(NINATUNE_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "NINATUNE_MPI=ON, but CMake found no MPI for C++ (apt-get install libopenmpi-dev)")
endif()
message(STATUS "ninatune: MPI executor ${NINATUNE_MPI}")

if(TARGET yaml-cpp::yaml-cpp)
  set(NINATUNE_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(NINATUNE_YAML_TARGET yaml-cpp)
endif()
if(TARGET NLopt::nlopt_cxx)
  set(NINATUNE_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(NINATUNE_NLOPT_TARGET NLopt::nlopt)
endif()

# --- Compiler flags shared by every target -----------------------------------------------
add_library(ninatune_warnings INTERFACE)
target_compile_options(ninatune_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
  # g++ 12 reports false -Wrestrict positives inside std::string at -O3 (GCC PR 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${NINATUNE_WERROR}>:-Werror>)
if(NINATUNE_SANITIZE)
  target_compile_options(ninatune_warnings INTERFACE
    -fsanitize=${NINATUNE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all
    # g++ 12 with sanitizers reports false -Wmaybe-uninitialized inside std::regex's
    # std::function members (libstdc++ headers), which -Werror would turn into a failure.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(ninatune_warnings INTERFACE -fsanitize=${NINATUNE_SANITIZE})
  # TSan needs an OpenMP runtime it can see through: libomp with its Archer tool (clang, which
  # find_package(OpenMP) then uses). g++'s libgomp is not instrumented, so TSan reports false
  # races at its barriers. scripts/tsan.sh configures the clang build and runs it.
  if(NINATUNE_SANITIZE MATCHES "thread" AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "NINATUNE_SANITIZE=thread with ${CMAKE_CXX_COMPILER_ID}: libgomp is not "
                    "TSan-aware and OpenMP regions will report false races; use clang "
                    "(scripts/tsan.sh)")
  endif()
endif()

# ninatune_layer(NAME [SOURCES ...] [DEPS ...]): one library per layer, alias ninatune::NAME.
function(ninatune_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(ninatune_${name} STATIC ${ARG_SOURCES})
    target_include_directories(ninatune_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(ninatune_${name} PUBLIC ${ARG_DEPS} PRIVATE ninatune_warnings)
  else()
    add_library(ninatune_${name} INTERFACE)
    target_include_directories(ninatune_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(ninatune_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(ninatune::${name} ALIAS ninatune_${name})
endfunction()

add_subdirectory(src)
add_subdirectory(identification)
add_subdirectory(tuners)
add_subdirectory(src/app)

option(NINATUNE_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(NINATUNE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(NINATUNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
