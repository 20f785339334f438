#!/usr/bin/env bash
# The project's test command (see README):
#   scripts/run_tests.sh             Release build in build/, everything built, the manual built
#                                    (target doc, fails on any Doxygen warning), ctest run
#   scripts/run_tests.sh --sanitize  ASan+UBSan build (Clang 14) in build-asan/, the whole suite
#                                    and ddt; set DDT_SANITIZE_TEST_REGEX to restrict ctest (-R)
#   scripts/run_tests.sh --sanitize --ci-subset
#                                    the same with only the test files that CI runs under the
#                                    sanitizers (DDT_SANITIZER_SUBSET in test/CMakeLists.txt)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

usage() { echo "usage: $0 [--sanitize [--ci-subset]]" >&2; exit 2; }
sanitize=0
subset=OFF
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    --ci-subset) subset=ON ;;
    *) usage ;;
  esac
done
if [[ $subset == ON ]] && ((!sanitize)); then usage; fi

if ((sanitize)); then
  bash scripts/install_dependencies.sh --sanitize
else
  bash scripts/install_dependencies.sh
fi

ctest_args=(--output-on-failure -j2)
# Unity batches (DDT_UNITY_BUILD) compile the CGAL instantiations that the test files (and the
# ddt sources) share once per batch: ddt_tests took about a fifth less CPU time to compile in
# Release from a cold cache (measured 2026-12-12 on the 2-core machine).
common_args=(-DDDT_UNITY_BUILD=ON -DDDT_BUILD_TESTS=ON -DDDT_BUILD_TOOLS=ON)
if ((sanitize)); then
  build=build-asan
  # Debug keeps CGAL's preconditions and assertions on (Release tests run without them); -O1 -g1
  # because CGAL-heavy test files take several times longer to compile at -O2 -g under ASan.
  # Clang, not the Release build's GCC: a second compiler's warnings and sanitizers, and a cold
  # build of the CI subset in 148 s instead of about 265 s (248 s of CPU against 423 s, measured
  # 2026-12-25 on the 2-core machine, the same flags and sources).
  bash scripts/configure.sh "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug \
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" -DDDT_SANITIZE=ON \
    -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DDDT_SANITIZER_SUBSET=$subset \
    "${common_args[@]}" -DDDT_BUILD_EXAMPLES=OFF -DDDT_BUILD_BENCHMARKS=OFF
  export ASAN_OPTIONS=detect_leaks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  if [[ -n "${DDT_SANITIZE_TEST_REGEX:-}" ]]; then
    ctest_args+=(-R "$DDT_SANITIZE_TEST_REGEX")
  fi
else
  build=build
  # Benchmarks are only checked to compile (-fsyntax-only, to keep them from rotting); ctest never
  # runs them. To run one, configure build/ with -DDDT_BENCHMARKS_SYNTAX_ONLY=OFF and build it.
  bash scripts/configure.sh "$build" -DCMAKE_BUILD_TYPE=Release \
    "${common_args[@]}" -DDDT_BUILD_EXAMPLES=ON -DDDT_BUILD_BENCHMARKS=ON \
    -DDDT_BENCHMARKS_SYNTAX_ONLY=ON
fi

cmake --build "$build" -j2
if ((!sanitize)); then
  # The user and reference manual (build/doc/html/index.html); Doxygen's warnings are errors
  # (WARN_AS_ERROR = FAIL_ON_WARNINGS in doc/Doxyfile.in). About a second.
  cmake --build "$build" --target doc
fi
ctest --test-dir "$build" "${ctest_args[@]}"
