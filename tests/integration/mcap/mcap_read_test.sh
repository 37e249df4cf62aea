#!/usr/bin/env bash
# integration.tools.mcap_read: recording.mcap, as heli-sim --mcap and the supervisor (under
# heli-launch) write it, read back by the MCAP project's own reader (read_recording.mjs, on
# @mcap/core from npm): CRCs valid, indexed, every message equal to the same run's
# timeseries.csv (and, for the supervisor's, heartbeats.csv). Each flies a 3 s copy of a shipped
# scenario.
# Usage: mcap_read_test.sh BIN_DIR DEPLOY_DIR WORK_DIR NODE_DIR
set -euo pipefail
bin="$1" deploy="$2" work="$3" node_dir="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
domain=174 # this test's own DDS domain
if [ ! -d "$node_dir/node_modules/@mcap/core" ]; then
  echo "mcap_read: no npm packages in $node_dir: ./tests/run.sh installs them (npm ci of" \
    "tests/integration/mcap/package-lock.json)" >&2
  exit 1
fi
rm -rf "$work"
mkdir -p "$work"
# ESM resolves packages from the script's own folder up: the reader runs from NODE_DIR.
cp "$here/read_recording.mjs" "$node_dir/read_recording.mjs"

# short NAME: a 3 s copy of deploy/scenarios/NAME.yaml with absolute paths.
short() {
  sed -e 's/^duration_s: .*/duration_s: 3.0/' -e "s#\.\./config/#$deploy/config/#g" \
    "$deploy/scenarios/$1.yaml" >"$work/$1_3s.yaml"
  echo "$work/$1_3s.yaml"
}

# GIVEN heli-sim --mcap on the disturbance scenario (torques in the plant state)
rc=0
"$bin/heli-sim" --scenario "$(short disturbance)" --out "$work/sim" --no-plots -q --mcap || rc=$?
[ "$rc" = 0 ] || [ "$rc" = 3 ] || { echo "heli-sim exit $rc" >&2; exit 1; }
# WHEN @mcap/core reads it THEN every message equals the CSV
node "$node_dir/read_recording.mjs" "$work/sim/recording.mcap" "$work/sim/timeseries.csv"

# GIVEN a lockstep run of the four services (the supervisor records)
rc=0
"$bin/heli-launch" --scenario "$(short paper)" --mode lockstep --domain "$domain" \
  --out "$work/launch" --no-plots >"$work/launch.txt" 2>&1 || rc=$?
[ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat "$work/launch.txt" >&2; exit 1; }
# WHEN @mcap/core reads it THEN every message equals the CSVs (rows and heartbeats), and
# heli-launch lists the file
node "$node_dir/read_recording.mjs" "$work/launch/recording.mcap" "$work/launch/timeseries.csv" \
  "$work/launch/heartbeats.csv"
grep -q "recording.mcap" "$work/launch.txt" || { cat "$work/launch.txt" >&2; exit 1; }

# GIVEN heli-sim without --mcap THEN no recording.mcap
"$bin/heli-sim" --scenario "$work/disturbance_3s.yaml" --out "$work/plain" --no-plots -q || true
if [ -e "$work/plain/recording.mcap" ]; then
  echo "heli-sim wrote recording.mcap without --mcap" >&2
  exit 1
fi
echo "mcap_read: passed"
