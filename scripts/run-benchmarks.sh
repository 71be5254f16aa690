#!/usr/bin/env bash
# The one command behind the assembly benchmark tables of docs/benchmarks.md:
#   scripts/run-benchmarks.sh [extra Google Benchmark flags, e.g. --benchmark_filter=cartpole]
# 1. installs the benchmark-only Debian packages (scripts/install-deps.sh --bench: Google
#    Benchmark, ADOL-C + Boost.System for the ADOL-C baseline, pagmo);
# 2. configures the `bench` preset (Release, TIDE_BUILD_BENCHMARKS=ON, build/bench) and builds
#    tide_bench_assembly and tide_bench_dual;
# 3. runs them, one after the other, writing Google Benchmark JSON to
#    benchmarks/results/assembly.json and benchmarks/results/dual.json;
# 4. prints the markdown tables (benchmarks/assembly/make_table.py), also saved as
#    benchmarks/results/assembly.md together with the command line and the machine.
# Environment: TIDE_BENCH_BUILD_DIR=<dir> skips steps 1-2 and uses the binaries of an existing
# Release build tree (<dir>/benchmarks/assembly/ or <dir>/assembly/); TIDE_BENCH_MAX_NODES
# lowers the largest mesh (default 100000 collocation nodes); JOBS sets build parallelism.
# Run it on an otherwise idle machine: the timings are CPU times of single-threaded code.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
results="$root/benchmarks/results"
mkdir -p "$results"

if [[ -z "${TIDE_BENCH_BUILD_DIR:-}" ]]; then
  scripts/install-deps.sh --bench
  cmake --preset bench
  cmake --build --preset bench --target tide_bench_assembly tide_bench_dual -j "${JOBS:-2}"
  bindir="$root/build/bench/benchmarks/assembly"
else
  bindir="$TIDE_BENCH_BUILD_DIR/benchmarks/assembly"
  [[ -x "$bindir/tide_bench_assembly" ]] || bindir="$TIDE_BENCH_BUILD_DIR/assembly"
fi

"$bindir/tide_bench_assembly" --benchmark_out="$results/assembly.json" \
  --benchmark_out_format=json "$@"
"$bindir/tide_bench_dual" --benchmark_out="$results/dual.json" --benchmark_out_format=json

{
  echo "Produced by: \`scripts/run-benchmarks.sh $*\`" \
       "(TIDE_BENCH_MAX_NODES=${TIDE_BENCH_MAX_NODES:-100000})"
  echo
  echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'), $(nproc) cores;" \
       "$(uname -sr); $(g++ --version | head -1); commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
  echo
  python3 "$root/benchmarks/assembly/make_table.py" "$results/assembly.json" "$results/dual.json"
} > "$results/assembly.md"
cat "$results/assembly.md"
