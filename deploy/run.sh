#!/usr/bin/env bash
# The main job: build what a run needs, then fly the paper's attitude test (paper section 4)
# with the tuned ADRC preset as four DDS processes (plant, sensors, controller, supervisor) in
# lockstep on this host, through heli-launch. Ends with the results table.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh"

usage() {
  cat <<EOF
Usage: ./deploy/run.sh [SCENARIO.yaml [OUT_DIR]] [-- extra arguments for heli-launch or heli-sim]

Installs the Debian packages the build lacks (as root; otherwise prints the apt-get line),
builds the programs a run needs into build/ (incremental; the tests and benchmarks are built by
./tests/run.sh), flies SCENARIO and prints a table of the results: per channel overshoot,
settling time, steady-state error and ESO error with each of the scenario's criteria, the
verdict, how the run ended and where its files are.

  SCENARIO.yaml  default deploy/scenarios/paper.yaml (the paper's steps, one channel at a
                 time); others in deploy/scenarios/ (disturbance, coupled, doublets, sweep, ...)
  OUT_DIR        default build/runs/<scenario name>/: summary.json, timeseries.csv,
                 recording.mcap (open it in Foxglove Studio or PlotJuggler), plots, logs
  -- ARGS        passed on, e.g. -- --preset paper, -- --mode realtime, -- --sensor-seed 7
                 (build/bin/heli-launch --help, build/bin/heli-sim --help)

Environment:
  HELI_RUN=sim        fly in one process (heli-sim) instead of four DDS processes
                      (launch, the default)
  HELI_BUILD_DIR=DIR  build folder (default build/, kept a Release build); a folder given
                      here keeps its own settings (build type, sanitizers)
  HELI_BUILD_LOG=FILE where the build's whole output goes (default BUILD_DIR/build.log)

Exit code: the run's: 0 completed and met every criterion; 1 bad input (the message names the
file, field and value); 2 a service could not start or DDS failed; 3 diverged, failed safe or
missed a criterion; 4 results could not be written; 5 a service lost the supervisor; 128 + N a
service killed by signal N. 1 when the build fails.
EOF
}

fail() {
  echo "deploy/run.sh: $*" >&2
  exit 1
}

positional=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  case "$1" in
    -h | --help)
      usage
      exit 0
      ;;
    -*) fail "unknown option '$1' (accepted: --help; SCENARIO.yaml [OUT_DIR] [-- ARGS])" ;;
  esac
  positional+=("$1")
  shift
done
[ "${1:-}" = "--" ] && shift
if [ ${#positional[@]} -gt 2 ]; then
  fail "'${positional[2]}': at most SCENARIO.yaml and OUT_DIR before '--' (see --help)"
fi
scenario="${positional[0]:-$HELI_ROOT/deploy/scenarios/paper.yaml}"
[ -f "$scenario" ] || fail "SCENARIO '$scenario' is not a file (accepted: a scenario YAML, e.g. deploy/scenarios/paper.yaml)"
out="${positional[1]:-$HELI_ROOT/build/runs/$(basename "${scenario%.yaml}")}"
case "${HELI_RUN:=launch}" in
  launch | sim) ;;
  *) fail "HELI_RUN='$HELI_RUN' (accepted: launch, the default: four processes; sim: one process)" ;;
esac

build="${HELI_BUILD_DIR:-$HELI_ROOT/build}"
heli_ensure_packages
if [ -n "${HELI_BUILD_DIR:-}" ]; then
  heli_build "$build" heli_apps
else
  heli_build "$build" heli_apps -DCMAKE_BUILD_TYPE=Release
fi
rc=0
if [ "$HELI_RUN" = "sim" ] || [ ! -x "$build/bin/heli-launch" ]; then
  heli_log "flying $scenario in one process (heli-sim)"
  "$build/bin/heli-sim" --scenario "$scenario" --out "$out" --mcap "$@" || rc=$?
else
  heli_log "flying $scenario as four processes, lockstep (heli-launch)"
  "$build/bin/heli-launch" --scenario "$scenario" --out "$out" --mode lockstep "$@" || rc=$?
fi
exit $rc
