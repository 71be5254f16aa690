#!/usr/bin/env bash
# Every table and figure of the paper's study, ours beside theirs, from one command.
#
#   scripts/reproduce-paper.sh OUT [--quick] [--fowt BINARY]
#
# OUT/runs     the co-design archives (SQLite) and their design files: tower-only at 45 MPa
#              (seeds 1-3), tower-and-blade at 45 MPa, tower-only at 90 MPa, the Pareto runs
# OUT/tables   every command's --json output, table3.md (scripts/codesign_table.py) and
#              summary.md (scripts/check_reproduction.py)
# OUT/figures  the co-design figures of each run, the Pareto front, the stress study, the
#              OLOC trajectories of the 12 m/s bin in waves beside still water
# OUT/timings.tsv  each step's command, exit status and wall seconds
#
# Rerunning with the same OUT resumes: a co-design run whose archive exists continues it
# (`--resume`; finished runs cost nothing), so a killed reproduction loses only the solves in
# flight. Without --fowt the release preset is built first (scripts/install-deps.sh installs
# what is missing). --quick: short horizons, small populations and budgets, fewer limits and
# caps; every file appears and every consistency check runs, but the numbers are not the
# paper's study (CTest runs it: fowt.reproduce_paper.quick). The full run's wall time on a
# 2-core machine is in docs/results.md. Exits 1 when a step failed or a check does not hold.
set -uo pipefail
usage() { echo "usage: scripts/reproduce-paper.sh OUT [--quick] [--fowt BINARY]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
out=$1
shift
quick=0
fowt=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --quick) quick=1 ;;
    --fowt) [[ $# -ge 2 ]] || usage; fowt=$2; shift ;;
    *) echo "reproduce-paper: unknown argument '$1'" >&2; usage ;;
  esac
  shift
done
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ -z "$fowt" ]]; then
  "$root/scripts/install-deps.sh" || exit 1
  (cd "$root" && cmake --workflow --preset release) || exit 1
  fowt=$root/build/release/examples/fowt/fowt
fi
[[ -x "$fowt" ]] || { echo "reproduce-paper: '$fowt' is not an executable fowt binary" >&2; exit 2; }
fowt=$(cd "$(dirname "$fowt")" && pwd)/$(basename "$fowt")
python=$(command -v /usr/bin/python3 || command -v python3)
mkdir -p "$out/runs" "$out/tables" "$out/figures" || exit 2
out=$(cd "$out" && pwd)
runs=$out/runs
tables=$out/tables
figures=$out/figures
timings=$out/timings.tsv
printf 'step\tstatus\tseconds\tcommand\n' > "$timings"
failed=0

# step NAME OUTPUT COMMAND...: runs COMMAND with stdout to OUTPUT (- for none), times it,
# records it; a failing step is reported and the others still run.
step() {
  local name=$1 output=$2
  shift 2
  echo "reproduce-paper: $name" >&2
  local start status
  start=$EPOCHREALTIME
  if [[ $output == - ]]; then "$@"; else "$@" > "$output"; fi
  status=$?
  printf '%s\t%d\t%s\t%s\n' "$name" "$status" "$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')" \
    "$*" >> "$timings"
  if [[ $status -ne 0 ]]; then
    echo "reproduce-paper: step '$name' exited $status" >&2
    failed=1
  fi
  return 0
}

# A co-design run: a new archive, or the existing one resumed.
codesign() {  # codesign NAME FLAGS...
  local name=$1
  shift
  local db=$runs/$name.sqlite
  if [[ -f $db ]]; then
    step "codesign $name" "$tables/codesign_$name.json" "$fowt" --json codesign --resume "$db" --quiet "${quick_flags[@]}" "$@"
  else
    step "codesign $name" "$tables/codesign_$name.json" "$fowt" --json codesign --db "$db" --quiet "${quick_flags[@]}" "$@"
  fi
}

if [[ $quick -eq 1 ]]; then
  quick_flags=(--horizon 20 --intervals 5 --nodes 3 --popsize 4 --max-evaluations 8)
  seeds=(1)
  limits=(45 90)
  stress_flags=(--limits 45 90 --horizon 60 --intervals 10)
  masses=300,350
  pareto_flags=(--horizon 20 --intervals 5 --nodes 3 --popsize 4 --max-evaluations 8)
  fd_steps=1e-3
  line_points=2
  gradient_flags=(--intervals 10 --nodes 3)
  ipopt_flags=(--horizon 20 --intervals 5 --nodes 3 --max-iterations 3)
else
  quick_flags=()
  seeds=(1 2 3)
  stress_flags=()
  masses=250,300,350
  pareto_flags=(--max-evaluations 1000)
  fd_steps=1e-2,1e-3,1e-4,1e-5
  line_points=41
  gradient_flags=()
  ipopt_flags=()
fi

# Table 3 and the co-design figures (paper sections 2.3, 3.1).
step "baseline aep" "$tables/baseline_aep.json" "$fowt" --json aep
step "baseline tower" "$tables/baseline_tower.json" "$fowt" --json tower
for seed in "${seeds[@]}"; do
  codesign "tower-45-seed$seed" --variables tower --stress-limit 45 --seed "$seed"
done
codesign tower-blade-45 --variables tower-blade --stress-limit 45 --seed 1
codesign tower-90 --variables tower --stress-limit 90 --seed 1
opt45=$runs/tower-45-seed1.sqlite.design.json
opt90=$runs/tower-90.sqlite.design.json
optblade=$runs/tower-blade-45.sqlite.design.json
archives=()
for seed in "${seeds[@]}"; do archives+=("$runs/tower-45-seed$seed.sqlite"); done
step "table 3" "$tables/table3.md" "$python" "$root/scripts/codesign_table.py" "${archives[@]}" \
  "$runs/tower-blade-45.sqlite" "$runs/tower-90.sqlite"
step "figures tower-45" - "$python" "$root/scripts/plot_codesign.py" "${archives[@]}" --out "$figures/codesign/tower-45"
step "bem baseline" - "$fowt" bem --csv "$tables/bem_baseline.csv"
step "bem tower-blade optimum" - "$fowt" --design "$optblade" bem --csv "$tables/bem_tower_blade_45.csv"
step "figures tower-blade-45" - "$python" "$root/scripts/plot_codesign.py" "$runs/tower-blade-45.sqlite" \
  --out "$figures/codesign/tower-blade-45" --blade-csv "$tables/bem_baseline.csv" "$tables/bem_tower_blade_45.csv"
step "figures tower-90" - "$python" "$root/scripts/plot_codesign.py" "$runs/tower-90.sqlite" --out "$figures/codesign/tower-90"

# Table 4 at the tower-only optimum, with the optimum's own AEP as its reference row.
step "optimum aep" "$tables/optimum_45_aep.json" "$fowt" --json --design "$opt45" aep
step "table 4" "$tables/table4_sensitivity.json" "$fowt" --json --design "$opt45" sensitivity

# Beyond the paper: the AEP's exact gradient in the tower (docs/fowt/gradient.md) at the
# baseline and at the optimum, against central differences over a sweep of steps; the AEP along
# a line through the optimum in each variable with the gradient's tangents (is it rugged?); the
# first-order prediction of Table 4 (scripts/check_reproduction.py); the gradient-based outer loop.
step "gradient baseline" "$tables/gradient_baseline.json" "$fowt" --json gradient --fd-steps "$fd_steps" \
  "${gradient_flags[@]}"
step "gradient optimum" "$tables/gradient_optimum_45.json" "$fowt" --json --design "$opt45" gradient \
  --fd-steps "$fd_steps" --line-points "$line_points" "${gradient_flags[@]}"
step "figures gradient baseline" - "$python" "$root/scripts/plot_gradient.py" "$tables/gradient_baseline.json" \
  "$figures/gradient/baseline"
step "figures gradient optimum" - "$python" "$root/scripts/plot_gradient.py" "$tables/gradient_optimum_45.json" \
  "$figures/gradient/optimum-45"
step "gradient codesign" "$tables/gradient_codesign_tower-45.json" "$fowt" --json codesign --optimizer ipopt --quiet \
  --variables tower --stress-limit 45 --design-out "$runs/ipopt-tower-45.design.json" "${ipopt_flags[@]}"

# Section 3.2: the stress-limit study of the two optima (Figs. 10-11).
step "stress study" "$tables/stress_study.json" "$fowt" --json stress-study --designs "$opt45" "$opt90" "${stress_flags[@]}"
step "figures stress study" - "$python" "$root/scripts/plot_studies.py" stress-study "$tables/stress_study.json" \
  --out "$figures/stress-study"

# Table 5: the printed case 1 and our optimum as case 1.
step "table 5 printed" "$tables/table5_printed.json" "$fowt" --json compare-cases
step "table 5 optimum" "$tables/table5_optimum.json" "$fowt" --json --design "$opt45" compare-cases

# Section 3.4: fatigue in still water and in waves, and one bin's trajectories in both.
step "fatigue still water" "$tables/fatigue_still.json" "$fowt" --json --design "$opt45" fatigue
step "fatigue waves" "$tables/fatigue_waves.json" "$fowt" --json --design "$opt45" fatigue --waves
step "oloc 12 m/s still water" "$tables/oloc_12_still.json" "$fowt" --json --design "$opt45" oloc --wind 12 \
  --out "$tables/oloc_12_still"
step "oloc 12 m/s waves" "$tables/oloc_12_waves.json" "$fowt" --json --design "$opt45" oloc --wind 12 --waves \
  --out "$tables/oloc_12_waves"
step "figures oloc still water and waves" - "$python" "$root/scripts/plot_fowt.py" \
  --trajectory "$tables/oloc_12_still/oloc_120.csv" "$tables/oloc_12_waves/oloc_120.csv" \
  --label "still water" "waves (Hs 6 m, Tp 10 s)" --out "$figures/oloc-waves"

# The paper's future work: AEP against tower mass.
step "pareto" "$tables/pareto.json" "$fowt" --json pareto --masses "$masses" --dir "$runs/pareto" --quiet "${pareto_flags[@]}"
step "figure pareto" - "$python" "$root/scripts/plot_studies.py" pareto "$tables/pareto.json" --out "$figures/pareto" \
  --optima "$tables/codesign_tower-45-seed1.json" --baseline "$tables/baseline_tower.json"

# The baseline gap, one modelling switch at a time (docs/results.md).
step "gap: drag in dynamics only" "$tables/gap_1_drag_dynamics.json" "$fowt" --json aep --tower-drag dynamics
step "gap: no tower drag" "$tables/gap_2_drag_none.json" "$fowt" --json aep --tower-drag none
step "gap: paper ballast" "$tables/gap_3_ballast.json" "$fowt" --json aep --tower-drag none --ballast-total-mass 7816.5
step "gap: free final rotor speed" "$tables/gap_4_free_final.json" "$fowt" --json aep --tower-drag none \
  --ballast-total-mass 7816.5 --free-final-rotor-speed

check_flags=()
[[ $quick -eq 1 ]] && check_flags=(--quick)
step "checks" "$tables/summary.md" "$python" "$root/scripts/check_reproduction.py" "$out" "${check_flags[@]}"
cat "$tables/summary.md"
total=$(awk -F'\t' 'NR > 1 { s += $3 } END { printf "%.0f", s }' "$timings")
echo "reproduce-paper: $(($(wc -l < "$timings") - 1)) steps, ${total} s; timings in $timings" >&2
exit $failed
