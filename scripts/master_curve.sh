#!/usr/bin/env bash
# Regenerates the master curves data/model/<geometry>_lambda<L>.curve.h5 (data/SOURCES.md) from
# protocols/master/<geometry>_lambda<L>.toml: the normal and the swollen cell at viscosity ratio L
# (0.1, the default, 0.2 or 0.35), D_xy +-0.002 (mesh (10,6)).
#   1. the seed: one case at 3.3 Pa from rest (protocols/master/seed_<geometry>_lambda<L>.toml);
#   2. the sweep with every case its own chain (mpirun, a rank per stress, one thread each), each started from
#      the converged shape nearest in Ca: the seed's, or one this output already holds.
# Cases run in build/master/ (reused and resumed when run again); only the curve table is copied
# into data/. A case that fails (exit 3 inside the sweep) is recorded as not converged and left
# out of every fit; a re-run keeps it (remove its case file to try it again, from the converged
# shape nearest in Ca).
# Usage: scripts/master_curve.sh [--lambda L] [normal|swollen ...] (default: --lambda 0.1 normal).
set -euo pipefail
cd "$(dirname "$0")/.."
lambda=0.1
if [ "${1:-}" = "--lambda" ]; then
  [ $# -ge 2 ] || { echo "master_curve.sh: --lambda needs a value" >&2; exit 2; }
  lambda=$2
  shift 2
fi
geometries=("$@")
[ ${#geometries[@]} -gt 0 ] || geometries=(normal)
mkdir -p build/master data/model
for g in "${geometries[@]}"; do
  name="${g}_lambda${lambda}"
  for f in "protocols/master/$name.toml" "protocols/master/seed_$name.toml"; do
    [ -f "$f" ] || { echo "master_curve.sh: no protocol $f (geometry '$g', --lambda $lambda)" >&2; exit 2; }
  done
  start=$(date +%s)
  # one rank per stress, so that every case is its own chain
  ranks=$(/usr/bin/python3 -c "import sys, tomllib; print(len(tomllib.load(open(sys.argv[1], 'rb'))['sweep']['shear_stress_Pa']))" \
          "protocols/master/$name.toml")
  mpi=(mpirun -n "$ranks" --oversubscribe --bind-to none)
  [ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
  ./build/vekta protocol "protocols/master/seed_$name.toml" -o "build/master/seed_$name.curve.h5" --threads "$(nproc)" --quiet
  "${mpi[@]}" ./build/vekta protocol "protocols/master/$name.toml" -o "build/master/$name.curve.h5" \
    --seed "build/master/seed_$name.curve.h5" --threads 1 || true  # failed cases: see the curve's converged column
  cp "build/master/$name.curve.h5" "data/model/$name.curve.h5"
  echo "master curve: data/model/$name.curve.h5 ($(( $(date +%s) - start )) s wall on $(nproc) cores)"
done
