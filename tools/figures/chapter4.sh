#!/bin/sh
# Regenerates docs/figures/ch4/ (the thesis' chapter-4 lookup claims, §4.1.3-§4.2) from a clean
# tree: a Release build of the chromocap CLI in build/figures, the 100k-entry database (seed 7,
# 192-bit learned codes) and a held-out query database (300 entries, seed 99, no codes), then
# `chromocap figure chapter4`, whose chapter4.md gets tools/figures/chapter4-notes.md (the
# hand-written reading of the numbers) and a "Machine and commands" section appended.
#
# The databases are kept in build/figures/ch4-data and reused when this build can read them (a
# file of an older format version is rebuilt). Building 100k entries takes ~8-9 minutes of the
# 2-core development machine; the measurement about 1-2 minutes.
#
# Environment: ENTRIES (100000), QUERIES (300), TIMED (30: brute-force searches timed),
# BUILD (build/figures), OUT (docs/figures/ch4), JOBS (2).
set -eu

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${BUILD:-$ROOT/build/figures}
OUT=${OUT:-$ROOT/docs/figures/ch4}
ENTRIES=${ENTRIES:-100000}
QUERIES=${QUERIES:-300}
TIMED=${TIMED:-30}
JOBS=${JOBS:-2}
SEED=7
QUERY_SEED=99
DATA=$BUILD/ch4-data
CLI=$BUILD/tools/chromocap/chromocap
DB=db-$ENTRIES-seed$SEED.chromodb
QDB=queries-$QUERIES-seed$QUERY_SEED.chromodb
case $OUT in /*) ;; *) OUT=$(pwd)/$OUT ;; esac

say() { printf '%s\n' "chapter4.sh: $*" >&2; }
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)

say "configuring and building the chromocap CLI (Release) in $BUILD"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" --target chromocap -j"$JOBS"

mkdir -p "$DATA" "$OUT"
cd "$DATA"
BUILD_LOG=$DATA/build-times.txt
: >"$BUILD_LOG.new"
# build_db FILE ARGS...: reuses FILE when this build's `db info` accepts it.
build_db() {
  file=$1
  shift
  if [ -f "$file" ] && "$CLI" db info "$file" >/dev/null 2>&1; then
    say "reusing $DATA/$file"
    grep -F "$file" "$BUILD_LOG" 2>/dev/null >>"$BUILD_LOG.new" || echo "$file: reused, build time not recorded" >>"$BUILD_LOG.new"
    return
  fi
  [ -f "$file" ] && say "$file is not readable by this build ($("$CLI" db info "$file" 2>&1 | head -1)); rebuilding"
  say "building $file: chromocap db build $*"
  "$CLI" db build "$@" -o "$file" | tee -a "$BUILD_LOG.new"
}
build_db "$DB" -n "$ENTRIES" --seed "$SEED"
build_db "$QDB" -n "$QUERIES" --seed "$QUERY_SEED" --code-bits 0
mv "$BUILD_LOG.new" "$BUILD_LOG"

say "measuring (chromocap figure chapter4)"
START=$(date +%s)
"$CLI" figure chapter4 --db "$DB" --queries "$QDB" --max-queries "$QUERIES" --timed-queries "$TIMED" --out "$OUT"
SECONDS_TAKEN=$(( $(date +%s) - START ))
LOAD_AFTER=$(cut -d' ' -f1-3 /proc/loadavg)

CPU=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
FLAGS=$(grep -o -w -E 'avx512_vpopcntdq|avx2|popcnt|sse4_2' /proc/cpuinfo | sort -u | tr '\n' ' ')
COMMIT=$(git -C "$ROOT" rev-parse --short HEAD)
DIRTY=$(git -C "$ROOT" status --porcelain --untracked-files=no | wc -l)
# Hand-written reading of the numbers, kept beside this script.
if [ -f "$ROOT/tools/figures/chapter4-notes.md" ]; then cat "$ROOT/tools/figures/chapter4-notes.md" >>"$OUT/chapter4.md"; fi
{
  echo "## Machine and commands"
  echo
  echo "- Date: $(date -u '+%Y-%m-%d %H:%M UTC'); commit $COMMIT ($DIRTY tracked files modified in the shared tree at the time)."
  echo "- Machine: $CPU, $(nproc) CPUs ($FLAGS), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), $(uname -sr), $(c++ --version | head -1)."
  echo "- Build: CMake Release (-O3), \`cmake -S . -B build/figures -G Ninja -DCMAKE_BUILD_TYPE=Release\`."
  echo "- Load average (1/5/15 min) before: $LOAD_BEFORE; after: $LOAD_AFTER (the machine is shared with other engineers' builds: times are inflated and noisy, ratios within the run are the useful part)."
  echo "- Measurement: ${SECONDS_TAKEN} s wall."
  echo
  echo '```sh'
  echo "tools/figures/chapter4.sh   # all of the below"
  echo "chromocap db build -n $ENTRIES --seed $SEED -o $DB"
  echo "chromocap db build -n $QUERIES --seed $QUERY_SEED --code-bits 0 -o $QDB"
  echo "chromocap figure chapter4 --db $DB --queries $QDB --max-queries $QUERIES --timed-queries $TIMED --out ${OUT#"$ROOT"/}"
  echo '```'
  echo
  echo "Database builds:"
  echo
  sed 's/^/    /' "$BUILD_LOG"
} >>"$OUT/chapter4.md"
say "wrote $OUT"
