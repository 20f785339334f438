#!/usr/bin/env bash
# Installs the Debian packages needed to build, test and benchmark the package and to build its
# manual (doxygen, graphviz; libjs-mathjax: MathJax 2 for the formulas, read offline).
# Idempotent: if everything is already installed it returns immediately without touching apt.
#   install_dependencies.sh          what the build, tests and benchmarks need
#   install_dependencies.sh --sanitize   that, plus clang-14 and its sanitizer runtimes
#                                        (scripts/run_tests.sh --sanitize)
#   install_dependencies.sh --fuzz       that, plus libFuzzer (scripts/run_fuzz.sh)
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache
  libcgal-dev libeigen3-dev libboost-dev libboost-program-options-dev libgmp-dev libmpfr-dev
  libgtest-dev libbenchmark-dev libtbb-dev libmetis-dev
  python3-matplotlib python3-scipy python3-numpy
  python3-dev pybind11-dev python3-pytest
  doxygen graphviz libjs-mathjax
)
case "${1:-}" in
  --sanitize) packages+=(clang-14 libclang-rt-14-dev) ;;
  --fuzz) packages+=(clang-14 libclang-rt-14-dev libfuzzer-14-dev) ;;
  "") ;;
  *) echo "usage: $0 [--sanitize|--fuzz]" >&2; exit 2 ;;
esac

missing=()
for pkg in "${packages[@]}"; do
  if [[ "$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install_dependencies: all ${#packages[@]} packages already installed"
  exit 0
fi

if ((EUID != 0)); then
  echo "install_dependencies: missing packages: ${missing[*]}" >&2
  echo "install_dependencies: must run as root to install them (e.g. sudo $0)" >&2
  exit 1
fi

echo "install_dependencies: installing missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${packages[@]}"
