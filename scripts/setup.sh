#!/usr/bin/env bash
# Installs exactly the Debian 12 packages ninatune needs to build, test and render its
# reports. Safe to run twice: apt-get skips what is installed already.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config
  # libraries (DESIGN.md section 1; ../STACK.md lists the versions)
  libeigen3-dev libceres-dev libnlopt-cxx-dev libsundials-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libbenchmark-dev
  # the MPI executor and its tests (mpirun); libsundials-dev pulls these in as well
  libopenmpi-dev openmpi-bin
  # figures in reports/ (Debian's matplotlib, run with /usr/bin/python3)
  python3 python3-matplotlib python3-numpy python3-yaml
  # the tuner benchmark against Optuna's samplers (reports/tuner_benchmark/; not the build)
  python3-optuna
  # the report's browser check (headless)
  chromium
  # libFuzzer targets (scripts/fuzz.sh): clang with its sanitizer and fuzzer runtimes
  clang libclang-rt-14-dev
  # ThreadSanitizer run (scripts/tsan.sh): LLVM's OpenMP runtime with its Archer tool, and
  # llvm-symbolizer for readable stacks
  libomp-14-dev llvm-14
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
# libsundials-dev's post-install prints a harmless 'no alternatives for petsc'.
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
