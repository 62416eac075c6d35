#!/usr/bin/env bash
# Slow validation suites (label "validation"): capsule dynamics against theory and published
# numerics. Not part of CI. Prints the measured numbers; each test asserts its target.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build -L validation --output-on-failure -V "$@"
