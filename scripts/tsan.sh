#!/usr/bin/env bash
# ThreadSanitizer run of the parallel tuner tests and of identify's several starts.
# Usage: scripts/tsan.sh [BUILD_DIR]   (default: build-tsan)
#
# What runs: every test that drives tuners/batch_evaluator.cc (OpenMP `parallel for` over
# the simulation jobs) with 2 threads, in process or through the `ninatune` executable:
#   Tune*     in process with MakeOpenMpEvaluator(2) (determinism, resume, constraints,
#             interrupt), and `ninatune tune --threads 2`; TuneProcessTest (kill/SIGINT, 1
#             thread) comes along with the prefix and is cheap;
#   Verify*, MonteCarloVerify*, Export*  in process with 2 threads, or `ninatune verify` /
#             `export` with the default thread count (= OMP_NUM_THREADS=2);
#   RunPipeline*  `ninatune run` (tune and verify stages, default thread count);
#   SplitMix64Test, Theorem2*  the rest of tests/tuners/ (not parallel, milliseconds);
#   IdentifyStartsCliTest, MultiStartTest.ForEachStart*  `ninatune identify --starts 3
#             --threads 2` (std::thread, identification/multi_start.h) and its thread pool;
#   IdentifyJackknifeCliTest.TheSamePlantFileAtAnyThreadCount  `identify --jackknife 3
#             --threads 2` (identification/jackknife.h, the same pool).
# OMP_NUM_THREADS=2 makes every "default threads" evaluator use two threads. Both the test
# binary and the `ninatune` it starts are TSan builds; every report of either process goes to
# a log file (log_path), and any such file, a test failure or a non-zero exit fails the run.
#
# Why clang + libomp + Archer, not g++: GCC's libgomp is not built with TSan, so TSan cannot
# see the synchronisation in its barriers and task handoff and reports false races on data
# handed from the worker threads to the master (e.g. `outcomes` after the implicit barrier).
# LLVM's libomp (Debian: libomp-14-dev) ships Archer (libarcher.so), an OMPT tool that tells
# TSan about OpenMP's happens-before edges (fork/join, barriers, tasks, critical, ordered).
# libomp loads it from OMP_TOOL_LIBRARIES; we set the full path so it cannot silently miss,
# and ARCHER_OPTIONS=verbose=1 makes it print one line that this script requires.
# With clang, find_package(OpenMP) picks -fopenmp=libomp by itself; the top CMakeLists.txt
# only warns when NINATUNE_SANITIZE=thread is asked of g++.
#
# The one TSan option beyond the defaults, ignore_noninstrumented_modules=1, is what the
# Archer documentation prescribes (Archer prints a warning without it). TSan never sees the
# plain loads and stores inside uninstrumented libraries (libomp, libstdc++.so, SUNDIALS,
# NLopt, yaml-cpp, Ceres); it only sees the libc calls they make (memset, memcpy, free), and
# without the libraries' internal atomics those give false reports. Seen without the option,
# Archer on: `ninatune verify` reports pthread_mutex_init (worker T1) against
# pthread_mutex_lock (main thread), both called from inside libomp.so.5 on libomp's own lock;
# a 10-line OpenMP loop reports libomp's allocator (___kmp_free's memset/free) reusing its
# thread-private buffers. The option drops access checks (and reports) in the interceptors
# called from such libraries; it keeps their synchronisation (mutexes) and every access of
# ninatune's own code, including the test code. What it costs: a race between our code and
# a memcpy/memset done inside one of those libraries would be missed. A canary (a deliberate
# `sum += i` race in an OpenMP loop, built and run with the same flags and options) must be
# reported first, so the set-up cannot be silently blind. tests/tsan.supp holds any
# suppression, each with its reason; a real race in ninatune code is fixed, never suppressed.
#
# Needs (scripts/setup.sh): clang, libclang-rt-14-dev (the TSan runtime), libomp-14-dev
# (libomp and libarcher), llvm-14 (llvm-symbolizer for readable stacks).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${1:-${root}/build-tsan}")"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.ccache}"

llvm_major="$(clang++ -dumpversion | cut -d. -f1)"
llvm_dir="/usr/lib/llvm-${llvm_major}"
archer="${llvm_dir}/lib/libarcher.so"
if [[ ! -f "${archer}" ]]; then
  echo "tsan: ${archer} not found (install libomp-${llvm_major}-dev)" >&2
  exit 1
fi

CC=clang CXX=clang++ cmake -S "${root}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DNINATUNE_SANITIZE=thread -DNINATUNE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "${build}" --target ninatune_tests ninatune

work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
mkdir -p "${work}/tmp" "${work}/reports"

filter='Tune*:Verify*:Export*:MonteCarloVerify*:SplitMix64Test.*:Theorem2*:RunPipeline*:IdentifyStartsCliTest.*:MultiStartTest.ForEachStart*:IdentifyJackknifeCliTest.TheSamePlantFileAtAnyThreadCount'
tsan_options="halt_on_error=1:ignore_noninstrumented_modules=1"
tsan_options+=":suppressions=${root}/tests/tsan.supp"
if [[ -x "${llvm_dir}/bin/llvm-symbolizer" ]]; then
  tsan_options+=":external_symbolizer_path=${llvm_dir}/bin/llvm-symbolizer"
fi

# Canary: the same compiler flags and run-time options must still catch a plain race in an
# OpenMP loop (an unsynchronised `sum += i`); otherwise a clean result would mean nothing.
cat >"${work}/canary.cc" <<'EOF_CANARY'
#include <cstdio>
int main() {
  double sum = 0;
#pragma omp parallel for num_threads(2)
  for (long i = 0; i < 1000; ++i) sum += static_cast<double>(i);
  std::printf("%g\n", sum);
}
EOF_CANARY
clang++ -O1 -g -fsanitize=thread -fopenmp "${work}/canary.cc" -o "${work}/canary"
mkdir -p "${work}/canary_reports"
if OMP_TOOL_LIBRARIES="${archer}" \
     TSAN_OPTIONS="${tsan_options}:log_path=${work}/canary_reports/tsan" \
     "${work}/canary" >/dev/null 2>&1 ||
   ! grep -qs "WARNING: ThreadSanitizer: data race" "${work}/canary_reports/"tsan*; then
  echo "tsan: FAILED: the canary race was not reported; the TSan set-up is blind" >&2
  exit 1
fi
echo "tsan: canary race reported as expected"

echo "tsan: ${build}/tests/ninatune_tests --gtest_filter='${filter}' (OMP_NUM_THREADS=2, Archer)"
set +e
(cd "${root}" &&
   OMP_NUM_THREADS=2 OMP_TOOL_LIBRARIES="${archer}" ARCHER_OPTIONS=verbose=1 \
   TSAN_OPTIONS="${tsan_options}:log_path=${work}/reports/tsan" TMPDIR="${work}/tmp" \
   NINATUNE_SHARED_DIR="${root}/../shared" \
   "${build}/tests/ninatune_tests" --gtest_filter="${filter}") 2>&1 | tee "${work}/tests.log"
rc=${PIPESTATUS[0]}
set -e

status=0
if ! grep -q "Archer detected OpenMP application with TSan" "${work}/tests.log"; then
  echo "tsan: FAILED: Archer did not start (OMP_TOOL_LIBRARIES=${archer});" \
    "OpenMP synchronisation would be invisible" >&2
  status=1
fi
if compgen -G "${work}/reports/tsan*" >/dev/null; then
  echo "tsan: FAILED: ThreadSanitizer reports (one file per process):" >&2
  for f in "${work}/reports/"tsan*; do
    echo "---- ${f##*/}" >&2
    cat "${f}" >&2
  done
  status=1
fi
if [[ ${rc} -ne 0 ]]; then
  echo "tsan: FAILED: ninatune_tests exited with ${rc}" >&2
  status=1
fi
if [[ ${status} -eq 0 ]]; then
  passed="$(grep -o '^\[  PASSED  \] [0-9]* tests' "${work}/tests.log" | grep -o '[0-9]*')"
  echo "tsan: clean (${passed} tests, no reports)"
fi
exit "${status}"
