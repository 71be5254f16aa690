#!/usr/bin/env bash
# Runs the whole test suite: installs missing packages, configures, builds, tests.
# Usage: scripts/test.sh [preset]   (default preset: ci; asan-ubsan runs it under the sanitizers)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-ci}"
scripts/install-deps.sh
cmake --workflow --preset "$preset"
