#!/usr/bin/env bash
# The main job: build heli-sim and run the paper's attitude test (paper section 4) with the
# tuned ADRC preset. Usage: ./deploy/run.sh [SCENARIO.yaml [OUT_DIR]] [-- extra heli-sim args]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh"

scenario="${1:-$HELI_ROOT/deploy/scenarios/paper.yaml}"
out="${2:-$HELI_ROOT/build/runs/$(basename "${scenario%.yaml}")}"
shift $(( $# > 2 ? 2 : $# ))
[ "${1:-}" = "--" ] && shift

heli_ensure_packages
heli_build "$HELI_ROOT/build" -DCMAKE_BUILD_TYPE=Release
heli_log "running $scenario"
rc=0
"$HELI_ROOT/build/bin/heli-sim" --scenario "$scenario" --out "$out" "$@" || rc=$?
echo
echo "Results: $out"
echo "  summary.json    per-channel tracking metrics (deg, s)"
echo "  timeseries.csv  the recorded signals (SI units in the column names)"
echo "  *.png           tracking, actuators, ESO estimates"
exit $rc
