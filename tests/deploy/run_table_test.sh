#!/usr/bin/env bash
# deploy.run: ./deploy/run.sh as the README's quick start runs it, on this test's build folder
# (up to date, so only the run and the table print): at most 40 lines, ending with the results
# table, every figure of which equals the run's summary.json (results_table_check.py), and the
# exit code unchanged. Three runs: the default (four processes, paper.yaml), HELI_RUN=sim on the
# disturbance scenario, and the paper preset, which misses its criteria (exit 3, FAIL cells).
# Then --help and bad arguments.
# Usage: run_table_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
root="$1"
export HELI_BUILD_DIR="$2"
work="$3"
# The build's output to this test's folder: the suite's build.log stays as tests/run.sh wrote it.
export HELI_BUILD_LOG="$work/build.log"
domain=166 # this test's own DDS domain
rm -rf "$work"
mkdir -p "$work"
cd "$root"

# fly NAME [ENV=VALUE ...] -- ARGS...: ./deploy/run.sh ARGS with the environment given, its
# output in WORK/NAME.txt, then the table checked against WORK/NAME/summary.json.
fly() {
  local name="$1" rc=0
  shift
  local envs=()
  while [ "$1" != "--" ]; do
    envs+=("$1")
    shift
  done
  shift
  env "${envs[@]}" ./deploy/run.sh "$@" >"$work/$name.txt" 2>&1 || rc=$?
  echo "--- $name: exit $rc, $(wc -l <"$work/$name.txt") lines"
  cat "$work/$name.txt"
  python3 "$root/tests/deploy/results_table_check.py" "$work/$name.txt" \
    "$work/$name/summary.json" "$rc"
}

fly launch HELI_RUN=launch -- deploy/scenarios/paper.yaml "$work/launch" -- --domain "$domain" \
  --no-plots
fly sim HELI_RUN=sim -- deploy/scenarios/disturbance.yaml "$work/sim" -- --no-plots
fly failing HELI_RUN=sim -- deploy/scenarios/paper.yaml "$work/failing" -- --preset paper --no-plots
grep -q "FAIL" "$work/failing.txt" || { echo "the paper preset's run shows no FAIL" >&2; exit 1; }

# --help: exit 0, the arguments and the environment it reads
help=$(./deploy/run.sh --help)
for word in SCENARIO.yaml OUT_DIR HELI_RUN HELI_BUILD_DIR HELI_BUILD_LOG build.log "Exit code"; do
  grep -qF -- "$word" <<<"$help" || { echo "--help does not mention $word" >&2; exit 1; }
done

# bad arguments: exit 1 and a message naming what was wrong and what is accepted
expect_refused() {
  local want="$1" rc=0 msg
  shift
  msg=$("$@" 2>&1) || rc=$?
  if [ "$rc" -ne 1 ] || ! grep -qF -- "$want" <<<"$msg"; then
    echo "expected exit 1 naming '$want' from: $*; got exit $rc: $msg" >&2
    exit 1
  fi
}
expect_refused "no/such.yaml" ./deploy/run.sh no/such.yaml
expect_refused "HELI_RUN='fast'" env HELI_RUN=fast ./deploy/run.sh
expect_refused "--frobnicate" ./deploy/run.sh --frobnicate
expect_refused "at most SCENARIO.yaml and OUT_DIR" ./deploy/run.sh deploy/scenarios/paper.yaml a b
echo "deploy.run: passed"
