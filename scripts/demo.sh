#!/usr/bin/env bash
# The README's main job: the demo ektacytometer protocol (protocols/demo.toml: 0.95, 3 and
# 9.49 Pa, mesh (10,6), each case run to its periodic steady state), a fit of G_s to the LoRRca
# healthy curve on 0.9-3.1 Pa (inside the model's Ca span for any G_s in its admissible range)
# with EI_max and SS½ of data and model, the curve plot, a picture of the cell at 3 Pa, and the
# one-file report. Output goes to DIR (default: demo/); the last line printed is the report's path.
# A second run reuses the finished cases (vekta protocol resumes), so it takes seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-demo}"
mkdir -p "$out"
data=data/published/lorrca_healthy_blank_2024.csv
./build/vekta protocol protocols/demo.toml -o "$out/demo.h5" --threads "$(nproc)"
./build/vekta fit "$data" --model "$out/demo.h5" --stress-range 0.9 3.1 --json > "$out/fit.json"
./build/vekta fit "$data" --model "$out/demo.h5" --stress-range 0.9 3.1 --lb
./build/vekta plot "$out/demo.h5" --data "$data" --stress-range 0.9 3.1 -o "$out/demo_curve.png"
./build/vekta render "$out/demo.h5.cases/case_001.h5" --view xy -o "$out/demo_cell_3Pa_xy.png"
echo "curve file: $out/demo.h5 (cases in $out/demo.h5.cases/, each with its .xdmf for ParaView);" \
     "fit: $out/fit.json; images: $out/demo_curve.png, $out/demo_cell_3Pa_xy.png; report:"
./build/vekta report "$out/demo.h5" --data "$data" --stress-range 0.9 3.1 -o "$out/report.html"
