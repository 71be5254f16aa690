#!/usr/bin/env bash
# The main job: installs missing packages, builds the release preset, and runs
# the flagship study (the FOWT baseline AEP when the FOWT example is built;
# before that, the classic examples with every transcription).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --workflow --preset release
bin=build/release/examples
if [[ -x "$bin/fowt/fowt" ]] && "$bin/fowt/fowt" aep --help >/dev/null 2>&1; then
  "$bin/fowt/fowt" aep "$@"
else
  for example in brachistochrone bryson_denham double_integrator linear_quadratic; do
    for method in trapezoidal hermite-simpson radau; do
      "$bin/classic/$example" --method "$method" --intervals 20
    done
  done
fi
