#!/usr/bin/env bash
# Bounded fuzzing of the ddt program's readers and option parser (libFuzzer with clang-14, under
# AddressSanitizer and UndefinedBehaviorSanitizer):
#   scripts/run_fuzz.sh [SECONDS_PER_TARGET]     (default 20; CI runs the default)
# Each target starts from its seeds in fuzz/seeds/<target>/ (the regression inputs of earlier
# findings among them) plus the bundled data files, and runs for the given time. A crash, a leak,
# a sanitizer report, an allocation over 2 GB, an input slower than 60 s (wall clock: a busy
# machine makes a 0.5 s input take 10 s) or a broken invariant of the harness fails the run; the
# input is kept in build-fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-20}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: $0 [SECONDS_PER_TARGET]" >&2; exit 2; }

bash scripts/install_dependencies.sh --fuzz

build=build-fuzz
bash scripts/configure.sh "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DDDT_BUILD_FUZZERS=ON -DDDT_BUILD_TESTS=OFF \
  -DDDT_BUILD_TOOLS=OFF -DDDT_BUILD_EXAMPLES=OFF -DDDT_BUILD_BENCHMARKS=OFF -DDDT_BUILD_PYTHON=OFF \
  >/dev/null
cmake --build "$build" -j2

# Seeds: the committed ones, and the bundled data files (the point-cloud target's first byte
# picks the reader: 0 xyz, 1 csv, 2 off, 3 ply; +4 reads an OFF/PLY as a reference mesh).
seeds="$build/seeds"
rm -rf "$seeds" "$build/artifacts"
mkdir -p "$build/artifacts"
for target in fuzz_csv fuzz_options fuzz_point_cloud fuzz_triangles; do
  mkdir -p "$seeds/$target" "$build/corpus/$target"
  cp fuzz/seeds/$target/* "$seeds/$target/" 2>/dev/null || true
done
for f in data/*.csv test/data/*.csv; do cp "$f" "$seeds/fuzz_csv/data-$(basename "$f")"; done
for f in data/*_triangles.txt test/data/*_triangles.txt; do
  { printf '\xff'; cat "$f"; } >"$seeds/fuzz_triangles/data-$(basename "$f")"
done
for f in data/*.off; do
  { printf '\x02'; cat "$f"; } >"$seeds/fuzz_point_cloud/data-$(basename "$f")"
  { printf '\x06'; cat "$f"; } >"$seeds/fuzz_point_cloud/reference-$(basename "$f")"
done
{ printf '\x01'; cat data/sharma_sha_plate_xyz.csv; } >"$seeds/fuzz_point_cloud/data-plate_xyz.csv"

run_target() {
  local target=$1 log="$build/artifacts/$1.log"
  if "$build/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=60 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$build/corpus/$target" "$seeds/$target" >"$log" 2>&1; then
    echo "fuzz: $target passed: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') runs in ${seconds} s"
  else
    echo "fuzz: $target FAILED (see $log); the last lines:" >&2
    tail -40 "$log" >&2
    return 1
  fi
}

status=0
# two at a time: the machines have two cores
run_target fuzz_point_cloud & a=$!
run_target fuzz_csv & b=$!
wait $a || status=1
wait $b || status=1
run_target fuzz_triangles & a=$!
run_target fuzz_options & b=$!
wait $a || status=1
wait $b || status=1
if ((status == 0)); then
  echo "4 passed, 0 failed"
else
  echo "fuzz: a target failed" >&2
fi
exit $status
