#!/usr/bin/env bash
# The main job: builds the ddt tool, fits the Clough-Tocher spline to the bundled data sets (the two
# Sharma-Sha seed problems and Franke's 100 nodes) and writes build/report/report.md with an energy
# table and pictures. Usage: scripts/run_main_job.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target ddt

ddt=build/bin/ddt
out=build/report
rm -rf "$out"
mkdir -p "$out"

fit() { # fit NAME ARGS...: one run, its report in $out/NAME.json
  local name=$1
  shift
  echo "ddt fit $* --report $out/$name.json"
  "$ddt" fit "$@" --report "$out/$name.json"
}

# Plate (Problem 1): planar data f = z over the Delaunay triangulation of the 4 corners ...
fit plate_delaunay --input data/sharma_sha_plate.csv --mesh-out "$out/plate_delaunay.off"
# ... and over the seed's own triangulation. That one folds over in the plane (both triangles lie
# on the same side of their shared edge), so ddt must reject it with exit status 2: record the
# message for the report instead of failing the job.
status=0
"$ddt" fit --input data/sharma_sha_plate.csv --triangles data/sharma_sha_plate_triangles.txt \
  --report "$out/plate_given.json" 2> "$out/plate_given.err" || status=$?
echo "plate with the seed triangulation (planar): exit status $status: $(cat "$out/plate_given.err")"
if ((status != 0 && status != 2)); then
  echo "unexpected exit status $status" >&2
  exit 1
fi
# In R^3 the seed triangulation is a valid (folded) surface: fit it in parametric surface mode.
fit plate_surface --input data/sharma_sha_plate_xyz.csv \
  --triangles data/sharma_sha_plate_triangles.txt --mesh-out "$out/plate_surface.off"

# Ship (Problem 2): parametric surface mode over the seed's triangulation.
fit ship --input data/sharma_sha_ship.csv --triangles data/sharma_sha_ship_triangles.txt \
  --mesh-out "$out/ship.off"

# Franke's F1 on Franke's 100 nodes, exact gradients, Delaunay.
fit franke_100 --input data/franke_100.csv --grid 101 --grid-out "$out/franke_100_grid.csv" \
  --mesh-out "$out/franke_100.off" --triangles-out "$out/franke_100_triangles.txt"

/usr/bin/python3 scripts/make_report.py "$out"
echo "report: $(pwd)/$out/report.md"
