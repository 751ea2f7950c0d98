#!/usr/bin/env bash
# Runs every benchmark: the Google Benchmark programs of the cores, then the
# match-throughput benchmark (a full-length match over DDS).
#   bench/run_benchmarks.sh BUILD_DIR [--half S]
set -euo pipefail
build=${1:?usage: run_benchmarks.sh BUILD_DIR [--half S]}
shift
for b in "$build"/bin/*_bench "$build"/bin/core_benchmarks; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b"
done
echo "== match_throughput"
"$build/bin/match_throughput" "$@"
