#!/usr/bin/env bash
# End-to-end checks of the co-design programs (registered with CTest by tests/codesign/CMakeLists.txt).
# Usage: cli_checks.sh CASE BINARY [MPIEXEC]
#   kill-resume   a run killed with SIGKILL mid-generation and resumed ends bit-identical to an uninterrupted run
#   mpi           mpirun -n 3 gives the same archive and result as the local backend
#   mpi-rank-dies under mpirun --enable-recovery, a worker rank killed with SIGKILL mid-run loses
#                 only its job, which is re-run: the same archive and result as the local backend
#   bad-input     foreign, missing and malformed inputs exit 2 and leave an existing archive untouched
# BINARY is actuator_codesign or fowt (the fowt runs use a short horizon and a small population).
set -euo pipefail
case_name=$1
bin=$2
mpiexec=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/tide_codesign_cli.XXXXXX")
trap 'rm -rf "$work"' EXIT
if [[ $(basename "$bin") == fowt ]]; then
  run=("$bin" codesign --horizon 20 --intervals 5 --nodes 3 --popsize 4 --quiet)
  budget=16
  kill_after=60   # scenario solves: inside generation 2 (23 per design)
  field='"aep_gwh"'
else
  run=("$bin" --quiet)
  budget=60
  kill_after=37
  field='"objective"'
fi
fail() { echo "FAILED: $*"; exit 1; }
same_result() {  # the x, objective and counts of two --json outputs, as text (17 digits)
  local a b
  a=$(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(repr(j["x"]), repr(j.get("objective", j.get("aep_gwh"))), j["evaluations"], j["generations"], j["termination"])' "$1")
  b=$(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(repr(j["x"]), repr(j.get("objective", j.get("aep_gwh"))), j["evaluations"], j["generations"], j["termination"])' "$2")
  [[ "$a" == "$b" ]] || fail "results differ: '$a' vs '$b'"
  echo "same result: $a"
}

case $case_name in
  kill-resume)
    "${run[@]}" --max-evaluations $budget --workers 2 --db "$work/whole.sqlite" --json > "$work/whole.json"
    set +e
    TIDE_CODESIGN_KILL_AFTER_SOLVES=$kill_after "${run[@]}" --max-evaluations $budget --workers 2 \
      --db "$work/cut.sqlite" --json > "$work/cut.json"
    code=$?
    set -e
    [[ $code -eq 137 ]] || fail "the run with TIDE_CODESIGN_KILL_AFTER_SOLVES=$kill_after exited $code, expected SIGKILL (137)"
    [[ ! -s "$work/cut.json" ]] || fail "the killed run printed a result"
    sleep 0.5
    pgrep -f "$work/cut.sqlite" >/dev/null && fail "workers of the killed run are still alive"
    "${run[@]}" --max-evaluations $budget --workers 2 --resume "$work/cut.sqlite" --json > "$work/resumed.json"
    grep -q '"resumed": *true' "$work/resumed.json" || fail "the resumed run does not say it resumed"
    same_result "$work/whole.json" "$work/resumed.json"
    python3 "$here/compare_archives.py" "$work/whole.sqlite" "$work/cut.sqlite" || fail "archives differ"
    ;;
  mpi)
    "${run[@]}" --max-evaluations $budget --workers 2 --db "$work/local.sqlite" --json > "$work/local.json"
    "$mpiexec" -n 3 --oversubscribe --allow-run-as-root "${run[@]}" --max-evaluations $budget \
      --db "$work/mpi.sqlite" --json > "$work/mpi.json"
    grep -q 'mpi x2' <(python3 -c 'import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute("select value from run where key=\"backend\"").fetchone()[0])' "$work/mpi.sqlite") \
      || fail "the mpirun archive was not written by the MPI backend with 2 solving ranks"
    same_result "$work/local.json" "$work/mpi.json"
    python3 "$here/compare_archives.py" "$work/local.sqlite" "$work/mpi.sqlite" || fail "archives differ"
    ;;
  mpi-rank-dies)
    "${run[@]}" --max-evaluations $budget --workers 2 --db "$work/local.sqlite" --json > "$work/local.json"
    # A hang must fail the test, not stall it: the run takes seconds.
    timeout 300 "$mpiexec" -n 3 --oversubscribe --allow-run-as-root --enable-recovery "${run[@]}" \
      --max-evaluations $budget --rank-timeout 3 --db "$work/dead.sqlite" --json > "$work/dead.json" 2> "$work/dead.err" &
    launcher=$!
    designs() {  # read-only: opening a missing archive must not create it before the run does
      [[ -f "$work/dead.sqlite" ]] || { echo 0; return; }
      python3 -c 'import sqlite3,sys
try: print(sqlite3.connect("file:" + sys.argv[1] + "?mode=ro", uri=True, timeout=5).execute("select count(*) from design").fetchone()[0])
except Exception: print(0)' "$work/dead.sqlite" 2>/dev/null || echo 0
    }
    for _ in $(seq 600); do [[ $(designs) -ge 10 ]] && break; sleep 0.1; done
    victim=""
    for p in $(pgrep -f "$work/dead.sqlite"); do
      tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=2' && victim=$p
    done
    [[ -n "$victim" ]] || fail "no process of rank 2 to kill"
    kill -9 "$victim"
    wait "$launcher" || fail "mpirun exited $? after rank 2 was killed: $(tail -3 "$work/dead.err")"
    grep -q 'rank 2 has not returned its job' "$work/dead.err" || fail "rank 0 did not notice the dead rank: $(cat "$work/dead.err")"
    same_result "$work/local.json" "$work/dead.json"
    python3 "$here/compare_archives.py" "$work/local.sqlite" "$work/dead.sqlite" || fail "archives differ"
    ;;
  bad-input)
    run+=(--max-evaluations 4)
    "${run[@]}" --workers 1 --db "$work/a.sqlite" --json > /dev/null
    sum=$(sha256sum "$work/a.sqlite" | cut -d' ' -f1)
    expect2() {  # expect2 "what" "message part" command...
      local what=$1 part=$2
      shift 2
      set +e
      "$@" > "$work/out.txt" 2> "$work/err.txt"
      local code=$?
      set -e
      [[ $code -eq 2 ]] || fail "$what: exit $code, expected 2 (stderr: $(head -c 300 "$work/err.txt"))"
      [[ $(wc -l < "$work/err.txt") -le 1 ]] || fail "$what: more than one line on stderr"
      grep -q -- "$part" "$work/err.txt" || fail "$what: stderr '$(cat "$work/err.txt")' does not name '$part'"
      echo "ok: $what -> $(cat "$work/err.txt")"
    }
    expect2 "an existing archive as --db" "already exists" "${run[@]}" --db "$work/a.sqlite"
    expect2 "a missing archive for --resume" "does not exist" "${run[@]}" --resume "$work/missing.sqlite"
    expect2 "resume with another seed" "'seed'" "${run[@]}" --seed 99 --resume "$work/a.sqlite"
    echo "not a database" > "$work/text.sqlite"
    expect2 "a text file as archive" "not a tide co-design archive" "${run[@]}" --resume "$work/text.sqlite"
    expect2 "neither --db nor --resume" "--db FILE" "${run[@]}"
    if [[ $(basename "$bin") == fowt ]]; then
      echo '{"bounds": {"t_base": [0.05, 0.01]}}' > "$work/space.json"
      expect2 "reversed bounds in the design space" "t_base" "${run[@]}" --design-space "$work/space.json" --db "$work/b.sqlite"
      [[ ! -e "$work/b.sqlite" ]] || fail "a bad design space created an archive"
      echo '{"bounds": {"t_bse": [0.01, 0.05]}}' > "$work/space.json"
      expect2 "an unknown key in the design space" "t_bse" "${run[@]}" --design-space "$work/space.json" --db "$work/b.sqlite"
      expect2 "a directory as design space" "$work" "${run[@]}" --design-space "$work" --db "$work/b.sqlite"
      expect2 "NaN stress limit" "stress-limit" "${run[@]}" --stress-limit nan --db "$work/b.sqlite"
      expect2 "an actuator archive resumed as a FOWT study" "'study'" "${run[@]}" --resume "$work/a.sqlite" --variables tower-blade
    fi
    [[ $(sha256sum "$work/a.sqlite" | cut -d' ' -f1) == "$sum" ]] || fail "the existing archive was changed"
    echo "the existing archive is unchanged"
    ;;
  *)
    fail "unknown case $case_name"
    ;;
esac
echo "1 passed, 0 failed"
