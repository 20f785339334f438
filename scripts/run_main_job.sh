#!/usr/bin/env bash
# The main job: builds the ddt tool, fits the Clough-Tocher spline to the bundled data sets (the two
# problems of Sharma and Sha (2006) and Franke's 100 nodes) over the Delaunay, the paper's and the
# data-dependent (ddt optimize) triangulations, and writes build/report/report.md with energy
# tables and pictures, then reconstructs smooth surfaces from point clouds (a synthetic hull, two
# separate synthetic pieces in one cloud, and the vertices of three scans).
# Usage: scripts/run_main_job.sh
# With DDT_EXE set, that executable is used and nothing is built; DDT_REPORT_DIR overrides the
# output folder (default build/report).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if [[ -z "${DDT_EXE:-}" ]]; then
  bash scripts/install_dependencies.sh
  bash scripts/configure.sh build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j2 --target ddt
fi
ddt=${DDT_EXE:-build/bin/ddt}
out=${DDT_REPORT_DIR:-build/report}
rm -rf "$out"
mkdir -p "$out"

run() { # run COMMAND NAME ARGS...: one run, its report in $out/NAME.json
  local command=$1 name=$2
  shift 2
  echo "ddt $command $* --report $out/$name.json"
  "$ddt" "$command" "$@" --report "$out/$name.json"
}
fit() { run fit "$@"; }
optimize() { run optimize "$@"; }

# Plate (Problem 1): planar data f = z over the Delaunay triangulation of the 4 corners ...
fit plate_delaunay --input data/sharma_sha_plate.csv --mesh-out "$out/plate_delaunay.off" \
  --grid 21 --grid-out "$out/plate_delaunay_grid.csv"
# ... and over the paper's own triangulation. That one folds over in the plane (both triangles lie
# on the same side of their shared edge), so ddt must reject it with exit status 2: record the
# message for the report instead of failing the job.
status=0
"$ddt" fit --input data/sharma_sha_plate.csv --triangles data/sharma_sha_plate_triangles.txt \
  --report "$out/plate_given.json" 2> "$out/plate_given.err" || status=$?
echo "plate with the paper's triangles (planar): exit status $status: $(cat "$out/plate_given.err")"
if ((status != 0 && status != 2)); then
  echo "unexpected exit status $status" >&2
  exit 1
fi
# In R^3 the paper's triangulation is a valid (folded) surface: fit it in parametric surface mode.
fit plate_surface --input data/sharma_sha_plate_xyz.csv \
  --triangles data/sharma_sha_plate_triangles.txt --mesh-out "$out/plate_surface.off"
# The data-dependent triangulations of the plate: from Delaunay (planar), and from the paper's
# triangulation in R^3 (parametric).
optimize plate_ddt --input data/sharma_sha_plate.csv --grid 21 --grid-out "$out/plate_ddt_grid.csv"
optimize plate_ddt_delaunay --input data/sharma_sha_plate.csv --criterion delaunay
optimize plate_surface_ddt --input data/sharma_sha_plate_xyz.csv \
  --triangles data/sharma_sha_plate_triangles.txt --triangles-out "$out/plate_surface_ddt.txt"

# Ship (Problem 2): parametric surface mode over the paper's triangulation, then optimized (with the
# vertex normals of the paper's mesh, and with normals re-estimated after each round).
fit ship --input data/sharma_sha_ship.csv --triangles data/sharma_sha_ship_triangles.txt \
  --mesh-out "$out/ship.off"
optimize ship_ddt --input data/sharma_sha_ship.csv --triangles data/sharma_sha_ship_triangles.txt \
  --mesh-out "$out/ship_ddt.off" --triangles-out "$out/ship_ddt_triangles.txt"
optimize ship_ddt_reestimated --input data/sharma_sha_ship.csv \
  --triangles data/sharma_sha_ship_triangles.txt --reestimate 5

# Franke's F1 on Franke's 100 nodes, exact gradients: Delaunay, then the energy and the Delaunay
# criteria ...
fit franke_100 --input data/franke_100.csv --grid 101 --grid-out "$out/franke_100_grid.csv" \
  --mesh-out "$out/franke_100.off" --triangles-out "$out/franke_100_triangles.txt"
optimize franke_100_ddt --input data/franke_100.csv --grid 101 \
  --grid-out "$out/franke_100_ddt_grid.csv" --triangles-out "$out/franke_100_ddt_triangles.txt"
optimize franke_100_ddt_delaunay --input data/franke_100.csv --criterion delaunay \
  --grid 101 --grid-out "$out/franke_100_ddt_delaunay_grid.csv"
# ... and with gradients estimated from the values alone (minimum global energy), re-estimated on
# each new triangulation.
fit franke_100_global_energy --input data/franke_100.csv --gradients global-energy --grid 101 \
  --grid-out "$out/franke_100_global_energy_grid.csv"
optimize franke_100_global_energy_ddt --input data/franke_100.csv --gradients global-energy \
  --reestimate 5 --grid 101 --grid-out "$out/franke_100_global_energy_ddt_grid.csv" \
  --triangles-out "$out/franke_100_global_energy_ddt_triangles.txt"
# ... and the Delaunay and the DDT splines' values and gradients at the stencil points of the
# report's maps of where the DDT changes the energy density and the error. The DDT is optimized
# again (deterministic: the same triangles, and the same planar element as the table's run).
/usr/bin/python3 scripts/make_report.py --write-stencil-queries "$out/stencil_queries.csv"
fit franke_100_stencil --input data/franke_100.csv --query "$out/stencil_queries.csv" \
  --query-gradients --query-out "$out/franke_100_stencil.csv"
optimize franke_100_ddt_stencil --input data/franke_100.csv --query "$out/stencil_queries.csv" \
  --query-gradients --query-out "$out/franke_100_ddt_stencil.csv"

# Point clouds to smooth surfaces (ddt reconstruct): a synthetic Wigley-type hull and a cloud of
# two separate pieces with their true surfaces, and the vertices of three meshes of CGAL's data set
# (the meshes are the references).
reconstruct() { # reconstruct NAME INPUT REFERENCE
  run reconstruct "reconstruct_$1" --input "$2" --reference "$3" --quiet \
    --uv-out "$out/reconstruct_$1_uv.off" --mesh-out "$out/reconstruct_$1_mesh.off" \
    --surface-out "$out/reconstruct_$1_surface.off"
}
/usr/bin/python3 benchmark/reconstruct_study.py --write-cloud wigley 3000 "$out/wigley.xyz"
reconstruct wigley "$out/wigley.xyz" "$out/wigley_truth.off"
# two separate pieces in one file, reconstructed one by one into one output of each kind
/usr/bin/python3 benchmark/reconstruct_study.py --write-cloud pieces 3000 "$out/pieces.xyz"
reconstruct pieces "$out/pieces.xyz" "$out/pieces_truth.off"
for scan in nefertiti mushroom patch-01; do
  reconstruct "$scan" "data/$scan.off" "data/$scan.off"
done

/usr/bin/python3 scripts/make_report.py "$out"
echo "report: $(cd "$out" && pwd)/report.md"
