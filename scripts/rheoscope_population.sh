#!/usr/bin/env bash
# Rheoscope populations at 3 Pa after Dobbe et al. 2002 (docs/validation.md, "Rheoscope
# populations"; issue 15, item 3): which spread of G_s, and which fraction of swollen cells, added
# to the oscillation of one cell, gives Dobbe's 95 % interval of width 0.168?
#   1. protocols/rheoscope/dobbe_swollen.toml: one G_s, a normal and a swollen cell, both from
#      rest; read with swollen_fraction 0 (the single cell type), 0.1, 0.25 and 0.5 (the two runs
#      are reused after the first);
#   2. protocols/rheoscope/dobbe_cv{0.05,0.1,0.15,0.2}.toml: lognormal G_s, 5 nodes each, every
#      node started from the converged normal cell of step 1 (the periodic state does not depend
#      on the start, docs/validation.md, "Ramp continuation").
# Usage: scripts/rheoscope_population.sh [N_B ...] runs both steps on each mesh (10,N_B) given, by
# `[accuracy] points` (default: 6, the resolution rule's mesh for the protocols' D_xy_abs_tol
# 0.002, then 8, whose D_xy range, and so the spread, lies within about 1 % of (10,14)'s at Ca
# 3.48, docs/validation.md, "Resolution"; the second runs only cv 0.05 and 0.1, which bracket
# the answer). Cases run in build/rheoscope/points_N_B/ under `mpirun -n 2` (reused and
# resumed when run again). Writes one
# JSON summary per population (*.json there), prints their spreads, and draws populations.png
# there (vekta plot). About 9 min on 2 cores on (10,6), 11 min on (10,8).
set -euo pipefail
cd "$(dirname "$0")/.."
mpi=(mpirun -n 2 --oversubscribe --bind-to none)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(6 8)
for nb in "${meshes[@]}"; do
  [[ $nb =~ ^[0-9]+$ ]] && [ "$nb" -ge 4 ] && [ "$nb" -le 16 ] ||
    { echo "rheoscope_population.sh: expected N_B values from 4 to 16, got '$nb'" >&2; exit 2; }
done
for nb in "${meshes[@]}"; do
  out=build/rheoscope/points_$nb
  mkdir -p "$out"
  on_mesh() { sed -e "s/^D_xy_abs_tol = .*/D_xy_abs_tol = 0.002/" -e "/^D_xy_abs_tol = /a points = $nb" "$1"; }
  for f in 0 0.1 0.25 0.5; do
    on_mesh protocols/rheoscope/dobbe_swollen.toml | sed "s/^swollen_fraction = .*/swollen_fraction = $f/" \
      > "$out/swollen$f.toml"
    "${mpi[@]}" ./build/vekta protocol "$out/swollen$f.toml" -o "$out/swollen.h5" --threads 1 --quiet --json \
      > "$out/swollen$f.json"
    cp "$out/swollen.h5" "$out/swollen$f.h5"  # this population's readings (its cases: swollen.h5.cases/)
  done
  cvs=(0.05 0.1 0.15 0.2)
  [ "$nb" -le 6 ] || cvs=(0.05 0.1)
  for cv in "${cvs[@]}"; do
    on_mesh "protocols/rheoscope/dobbe_cv$cv.toml" > "$out/cv$cv.toml"
    "${mpi[@]}" ./build/vekta protocol "$out/cv$cv.toml" -o "$out/cv$cv.h5" \
      --seed "$out/swollen.h5" --threads 1 --quiet --json > "$out/cv$cv.json"
  done
  ./build/vekta plot "$out/swollen0.h5" "$out/cv0.05.h5" "$out/cv${cvs[-1]}.h5" "$out/swollen0.25.h5" \
    -o "$out/populations.png"
  for j in "$out"/swollen0.json "$out"/cv*.json "$out"/swollen0.?*.json; do
    /usr/bin/python3 - "$j" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))["rheoscope"][0]
print(f"{sys.argv[1]}: mean {d['D_xy_mean']:.4f} sd {d['D_xy_sd']:.4f} "
      f"2-SD interval width {d['interval_2sd_width']:.4f}, "
      f"2.5-97.5 % width {d['percentiles_2_5_97_5'][1] - d['percentiles_2_5_97_5'][0]:.4f}"
      + ("" if d["converged"] else " (NOT CONVERGED)"))
PY
  done
  echo "$out/populations.png"
done
