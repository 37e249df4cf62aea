#!/usr/bin/env bash
# run_fuzzer.sh FUZZER MAX_LEN CORPUS_DIR CRASH_DIR SEED_DIR...: one libFuzzer run of
# HELI_FUZZ_SECONDS (default 60) [s] from the seeds and the corpus kept from earlier runs; new
# inputs are kept in CORPUS_DIR, a crashing input is written to CRASH_DIR. Exit 0 only with no
# crash; the last lines report the executions done.
set -euo pipefail
fuzzer="$1" max_len="$2" corpus="$3" crashes="$4"
shift 4
seconds="${HELI_FUZZ_SECONDS:-60}"
mkdir -p "$corpus" "$crashes"
# Scratch files of the loader targets stay in the build folder, also when a run is killed.
export TMPDIR="$corpus/../../tmp"
mkdir -p "$TMPDIR"
# -timeout: an input that takes 10 s is a hang; -rss_limit_mb: a blow-up is a finding.
"$fuzzer" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" "$@" 2>&1 | tail -n 40
status=${PIPESTATUS[0]}
echo "$(basename "$fuzzer"): exit $status after ${seconds} s"
exit "$status"
