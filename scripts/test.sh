#!/usr/bin/env bash
# Build and run the unit tests (the CI suite). Validation runs: scripts/validate.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build -L unit --output-on-failure -j"$(nproc)"
