#!/usr/bin/env bash
# run-fuzzers.sh [-n RUNS] [-j JOBS] [-b BUILD_DIR] [--no-results] [target ...]
#
# The fuzzing campaign (issue 10 point 5): runs each libFuzzer target of the `fuzz` preset for
# RUNS executions (default 1000000) on a scratch corpus seeded from fuzz/corpus/<target>/, and
# writes one row per target — executions, seconds, exec/s, corpus size, coverage, crashes —
# into docs/RESULTS.md between the "fuzz-campaign" markers (unless --no-results). A crash
# input is kept in BUILD_DIR/fuzz/campaign/<target>/crashes/ and the script exits 1.
# Builds the fuzz preset first if needed. Targets default to every *_fuzzer built.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=1000000 jobs=1 build=$root/build/fuzz results=1 targets=()
while [ $# -gt 0 ]; do
  case $1 in
    -n) runs=$2; shift 2;;
    -j) jobs=$2; shift 2;;
    -b) build=$2; shift 2;;
    --no-results) results=0; shift;;
    -h|--help) sed -n '2,10p' "$0"; exit 0;;
    -*) echo "run-fuzzers: unknown option $1" >&2; exit 2;;
    *) targets+=("$1"); shift;;
  esac
done
cd "$root"
if [ ! -f "$build/CMakeCache.txt" ]; then cmake --preset fuzz > /dev/null; fi
cmake --build "$build" --target chromocap_fuzzers -j "$jobs"
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$build"/fuzz/*_fuzzer; do targets+=("$(basename "$f" _fuzzer)"); done
fi
campaign=$build/fuzz/campaign
rows=() failed=0
for t in "${targets[@]}"; do
  bin=$build/fuzz/${t}_fuzzer
  [ -x "$bin" ] || { echo "run-fuzzers: no fuzzer $bin" >&2; exit 1; }
  dir=$campaign/$t
  rm -rf "$dir"; mkdir -p "$dir/corpus" "$dir/crashes"
  echo "== $t: $runs runs"
  start=$(date +%s.%N)
  set +e
  "$bin" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$dir/crashes/" "$dir/corpus" "$root/fuzz/corpus/$t" > "$dir/log" 2>&1
  rc=$?
  set -e
  secs=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$dir/log" | tail -1 | grep -o '[0-9]*' || echo 0)
  corpus_n=$(find "$dir/corpus" -type f | wc -l)
  crashes=$(find "$dir/crashes" -type f | wc -l)
  [ "$rc" -eq 0 ] && [ "$crashes" -eq 0 ] || failed=1
  verdict=$([ "$rc" -eq 0 ] && [ "$crashes" -eq 0 ] && echo "none" || echo "**$crashes (exit $rc), see $dir**")
  rate=$(awk -v e="$execs" -v s="$secs" 'BEGIN { printf "%d", (s > 0 ? e / s : 0) }')
  printf '%s: %s execs in %.0f s (%s/s), cov %s, corpus %s, crashes %s\n' "$t" "$execs" "$secs" "$rate" "$cov" "$corpus_n" "$crashes"
  rows+=("| \`${t}_fuzzer\` | $execs | $(printf '%.0f' "$secs") | $rate | $cov | $corpus_n | $verdict |")
done

if [ "$results" = 1 ]; then
  table=$(mktemp)
  {
    echo "<!-- fuzz-campaign:begin (written by tools/fuzz/run-fuzzers.sh) -->"
    echo "Campaign of $(date -u +%Y-%m-%d), \`tools/fuzz/run-fuzzers.sh -n $runs\`, one target at a time on the"
    echo "2-core development machine (shared; load average $(cut -d' ' -f1 /proc/loadavg) at the end), clang $(clang++ --version | head -1 | grep -o '[0-9][0-9.]*' | head -1), ASan + UBSan:"
    echo
    echo "| target | executions | seconds | exec/s | coverage (edges) | corpus | crashes |"
    echo "|---|---|---|---|---|---|---|"
    printf '%s\n' "${rows[@]}"
    echo "<!-- fuzz-campaign:end -->"
  } > "$table"
  python3 - "$root/docs/RESULTS.md" "$table" <<'PY'
import re, sys
path, table = sys.argv[1], open(sys.argv[2]).read().rstrip("\n")
text = open(path).read()
pattern = re.compile(r"<!-- fuzz-campaign:begin.*?<!-- fuzz-campaign:end -->", re.S)
if not pattern.search(text):
    sys.exit("run-fuzzers: docs/RESULTS.md has no fuzz-campaign markers (the Fuzzing section)")
open(path, "w").write(pattern.sub(lambda _: table, text))
PY
  rm -f "$table"
  echo "run-fuzzers: results written to docs/RESULTS.md"
fi
exit $failed
