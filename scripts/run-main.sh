#!/usr/bin/env bash
# The main job: installs missing packages, builds the release preset, and prints the
# baseline FOWT annual energy production (`fowt aep`; arguments are passed to it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --workflow --preset release
exec build/release/examples/fowt/fowt aep "$@"
