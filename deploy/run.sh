#!/usr/bin/env bash
# The main job: build, then fly the paper's attitude test (paper section 4) with the tuned ADRC
# preset as four DDS processes (plant, sensors, controller, supervisor) in lockstep on this
# host, through heli-launch.
# Usage: ./deploy/run.sh [SCENARIO.yaml [OUT_DIR]] [-- extra heli-launch args]
#   HELI_RUN=sim ./deploy/run.sh ...   the same run in one process (heli-sim)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh"

scenario="${1:-$HELI_ROOT/deploy/scenarios/paper.yaml}"
out="${2:-$HELI_ROOT/build/runs/$(basename "${scenario%.yaml}")}"
shift $(( $# > 2 ? 2 : $# ))
[ "${1:-}" = "--" ] && shift

heli_ensure_packages
heli_build "$HELI_ROOT/build" -DCMAKE_BUILD_TYPE=Release
rc=0
if [ "${HELI_RUN:-launch}" = "sim" ] || [ ! -x "$HELI_ROOT/build/bin/heli-launch" ]; then
  heli_log "running $scenario in one process (heli-sim)"
  "$HELI_ROOT/build/bin/heli-sim" --scenario "$scenario" --out "$out" "$@" || rc=$?
else
  heli_log "running $scenario as four processes, lockstep (heli-launch)"
  "$HELI_ROOT/build/bin/heli-launch" --scenario "$scenario" --out "$out" --mode lockstep "$@" ||
    rc=$?
fi
echo
echo "Results: $out"
echo "  summary.json    per-channel tracking metrics (deg, s)"
echo "  timeseries.csv  the recorded signals (SI units in the column names)"
echo "  *.png           tracking, actuators, ESO estimates"
echo "  *.log           what each process did"
exit $rc
