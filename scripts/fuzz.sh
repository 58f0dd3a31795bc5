#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang in build-fuzz/ and runs each for
# SECONDS (default 60) on a scratch copy of its seed corpus. Prints the executions per
# target; exits non-zero if any target crashed (the crashing input is copied to
# tests/fuzz/crashers/<target>/, where tests/io/fuzz_regression_test.cc replays it).
# Needs: clang, libclang-rt-14-dev (libFuzzer and the sanitizer runtimes).
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${NINATUNE_FUZZ_BUILD_DIR:-${root}/build-fuzz}"
targets=(rig_log yaml_loaders experiment_spec scenario tuning_problem export_input)

CC=clang CXX=clang++ cmake -S "${root}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DNINATUNE_BUILD_FUZZERS=ON -DNINATUNE_BUILD_TESTS=OFF -DNINATUNE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "${build}" --target "${targets[@]/%/_fuzzer}"

# The YAML node budget (src/io/text_file.h) is lowered for the fuzz run: an alias bomb is then
# refused after 1e5 nodes instead of 1e6, which under the fuzzer's instrumentation is the
# difference between 0.4 s and 4 s per input (a mutated bomb near the 10 s -timeout would be
# reported as a hang). The refusal path is the same; only the count differs.
export NINATUNE_MAX_YAML_NODES="${NINATUNE_MAX_YAML_NODES:-100000}"

work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
status=0
total=0
for target in "${targets[@]}"; do
  corpus="${work}/${target}"
  artifacts="${work}/${target}_artifacts/"
  mkdir -p "${corpus}" "${artifacts}"
  cp "${root}/tests/fuzz/corpus/${target}/"* "${corpus}/"
  log="${work}/${target}.log"
  set +e
  (cd "${work}" && "${build}/tests/fuzz/${target}_fuzzer" "${corpus}" \
     -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
     -artifact_prefix="${artifacts}" >"${log}" 2>&1)
  rc=$?
  set -e
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "${log}" | grep -o '[0-9]*$' | tail -1)"
  if [[ -z "${runs}" ]]; then
    runs="$(grep -o '^#[0-9]*[[:space:]]*DONE' "${log}" | grep -o '[0-9]*' | tail -1)"
  fi
  runs="${runs:-0}"
  total=$((total + runs))
  # A slow-unit artifact with exit 0 is an input libFuzzer saw take longer than 10 s once; on a
  # loaded machine that can be the machine. Each is replayed alone under the same 10 s limit:
  # one that finishes is reported and dropped, one that does not stays a failure.
  if [[ ${rc} -eq 0 ]]; then
    for slow in "${artifacts}"slow-unit-*; do
      [[ -e "${slow}" ]] || continue
      start_ns="$(date +%s%N)"
      if timeout 10 "${build}/tests/fuzz/${target}_fuzzer" -runs=1 "${slow}" >/dev/null 2>&1; then
        echo "${target}: $(basename "${slow}") replays alone in $(( ($(date +%s%N) - start_ns) / 1000000 )) ms (slow only under load; dropped)"
        rm -f "${slow}"
      fi
    done
  fi
  if [[ ${rc} -ne 0 ]] || compgen -G "${artifacts}*" >/dev/null; then
    status=1
    mkdir -p "${root}/tests/fuzz/crashers/${target}"
    cp "${artifacts}"* "${root}/tests/fuzz/crashers/${target}/" 2>/dev/null || true
    echo "${target}: CRASH after ${runs} executions (exit ${rc}); input kept in tests/fuzz/crashers/${target}/"
    grep -m1 -A20 -E 'ERROR: |runtime error|deadly signal|terminate called' "${log}" || tail -30 "${log}"
  else
    echo "${target}: ${runs} executions in ${seconds} s, no crash"
  fi
done
echo "total: ${total} executions"
exit "${status}"
