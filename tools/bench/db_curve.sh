#!/usr/bin/env bash
# The measured curve behind ./run.sh's default database (issue 8, point 7): databases of several
# sizes, articulation/orientation splits and orientation envelopes, each built on one core and
# scored with `chromocap evaluate` (all five sequences, 90 frames, seed 1, desk background).
# Writes docs/figures/db-curve/{curve.csv,curve.md,curve.png} and replaces the table between
# the db-curve markers in docs/RESULTS.md.
#
# Databases are kept in $DBS and reused when this build's `db info` accepts them (their build
# times in a .time file beside them), and so are their scores unless the CLI is newer, so a
# re-run after a tracker change only re-evaluates:
#   tools/bench/db_curve.sh                 # ~18 CPU minutes the first time (~40 min wall on
#                                           # the shared 2-vCPU machine), ~5 CPU minutes after
#   REBUILD=1 tools/bench/db_curve.sh       # rebuild every database (after a builder change)
#
# Environment: BUILD (build/host-release; configured and built here), DBS (/work/dbs/curve),
# OUT (docs/figures/db-curve), CONFIGS (entries:orientations:max_tilt:max_roll[:seed], space
# separated; seed 1 unless given), FRAMES (90), SEED (1), NICE (10), REBUILD (0), NO_BUILD (1:
# use the CLI in BUILD as it is), BUILD_TYPE (read from $BUILD/CMakeCache.txt), RESULTS
# (docs/RESULTS.md; empty: leave it alone). The measured run (docs/RESULTS.md) was
#   BUILD=<a copy of the RelWithDebInfo CLI> BUILD_TYPE=RelWithDebInfo NICE=0 tools/bench/db_curve.sh
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${BUILD:-$ROOT/build/host-release}
DBS=${DBS:-/work/dbs/curve}
OUT=${OUT:-$ROOT/docs/figures/db-curve}
FRAMES=${FRAMES:-90}
SEED=${SEED:-1}
NICE=${NICE:-10}
REBUILD=${REBUILD:-0}
RESULTS=${RESULTS-$ROOT/docs/RESULTS.md}
# Size series at the builder's defaults (25 orientations per articulation, tilt 60, roll 180),
# then at 20,000 entries: other articulation x orientation splits, envelopes and a second
# sampling seed (how much of a difference between sizes is the luck of the sample).
CONFIGS=${CONFIGS:-"5000:25:60:180 10000:25:60:180 20000:25:60:180 40000:25:60:180 80000:25:60:180
  20000:10:60:180 20000:100:60:180 20000:25:45:180 20000:25:75:180 20000:25:60:180:2 10000:25:60:180:2"}
CLI=$BUILD/tools/chromocap/chromocap

say() { printf 'db_curve.sh: %s\n' "$*" >&2; }
command -v gnuplot >/dev/null || { say "gnuplot is missing (Debian gnuplot-nox; tools/install-deps.sh)"; exit 2; }

if [ "$BUILD" = "$ROOT/build/host-release" ] && [ "${NO_BUILD:-0}" != 1 ]; then
  say "building the chromocap CLI (host-release)"
  (cd "$ROOT" && cmake --preset host-release >/dev/null && cmake --build --preset host-release -j2 --target chromocap >/dev/null)
fi
[ -x "$CLI" ] || { say "no chromocap CLI at $CLI"; exit 2; }
mkdir -p "$DBS" "$OUT"
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)
# The build type for the report: the build tree's, or BUILD_TYPE when the CLI was copied out.
BUILD_TYPE=${BUILD_TYPE:-$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD/CMakeCache.txt" 2>/dev/null)}

CSV=$OUT/curve.csv
echo "entries,orientations,articulations,max_tilt,max_roll,build_cpu_s,build_wall_s,bytes,sequence,frames,tracked,joint_mm,median_mm,baseline_mm,ratio,px,lookup_ms,frame_ms,seed" >"$CSV.new"

for config in $CONFIGS; do
  IFS=: read -r n orient tilt roll dbseed <<<"$config"
  dbseed=${dbseed:-1}
  db=$DBS/db-$n-o$orient-t$tilt-r$roll$( [ "$dbseed" = 1 ] || echo "-seed$dbseed").chromodb
  if [ "$REBUILD" = 1 ] || ! "$CLI" db info "$db" >/dev/null 2>&1 || [ ! -f "$db.time" ]; then
    say "building $n entries ($orient orientations per articulation, tilt $tilt, roll $roll, seed $dbseed), one thread"
    # bash's time: wall, user and system seconds of the single-threaded build.
    TIMEFORMAT='%R %U %S'
    { time nice -n "$NICE" "$CLI" db build -q --threads 1 -n "$n" --orientations "$orient" \
        --max-tilt "$tilt" --max-roll "$roll" --seed "$dbseed" -o "$db" >/dev/null; } 2>"$db.time.raw"
    awk '{ printf "%.1f %.1f\n", $2 + $3, $1 }' "$db.time.raw" >"$db.time"
    rm -f "$db.time.raw"
  else
    say "reusing $db"
  fi
  read -r cpu wall <"$db.time"
  bytes=$(stat -c %s "$db")
  arts=$(( (n + orient - 1) / orient ))
  # Scored again when the CLI (the tracker) or the database is newer than the last score.
  eval=$db.eval-f$FRAMES-s$SEED.md
  if [ -f "$eval" ] && [ "$eval" -nt "$CLI" ] && [ "$eval" -nt "$db" ]; then
    say "reusing the score of $db"
  else
    say "evaluating $db"
    nice -n "$NICE" "$CLI" evaluate --db "$db" --frames "$FRAMES" --seed "$SEED" --markdown "$eval.new" >/dev/null
    mv "$eval.new" "$eval"
  fi
  # Rows: | sequence | frames | tracked | mean / median | baseline | ratio | 2-D | jitter | box on hand % | stages... | total |
  awk -F'|' -v pre="$n,$orient,$arts,$tilt,$roll,$cpu,$wall,$bytes" -v seed="$dbseed" 'NR > 2 {
      gsub(/ /, "", $0); split($5, e, "/");
      printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", pre, $2, $3, $4, e[1], e[2], $6, $7, $8, $15, $(NF - 1), seed }' \
    "$eval" >>"$CSV.new"
done
mv "$CSV.new" "$CSV"

# The Markdown table: one row per database, per-sequence error (ratio to the mean-pose
# baseline), then the means.
awk -F, 'function thousands(v) { return v >= 1000 ? sprintf("%d,%03d", v / 1000, v % 1000) : v }
  NR == 1 { next }
  { key = $1 ":" $2 ":" $4 ":" $5 ":" $19
    if (!(key in seen)) { seen[key] = 1; order[++rows] = key
      head[key] = sprintf("| %s | %d x %d | %s / %s | %s | %.0f (%.0f) | %.1f |", thousands($1), $3, $2, $4, $5, $19, $6, $7, $8 / 1048576) }
    cell[key] = cell[key] sprintf(" %.1f (%.2f)%s |", $12, $15, $11 < $10 ? " *" : "")
    mm[key] += $12; ratio[key] += $15; px[key] += $16; ms[key] += $17; count[key]++
    if (!(seq_seen[$9]++)) seqs = seqs " " $9 " |" }
  END {
    print "| entries | articulations x orientations | max tilt / roll (deg) | seed | build s, one core: CPU (wall) | MB |" seqs " mean mm | mean ratio | mean 2-D px | lookup ms |"
    line = "|---|---|---|---|---|---|"; n = split(seqs, s, "|"); for (i = 1; i < n; i++) line = line "---|"
    print line "---|---|---|---|"
    for (r = 1; r <= rows; r++) { k = order[r]; c = count[k]
      printf "%s%s **%.1f** | %.2f | %.1f | %.1f |\n", head[k], cell[k], mm[k] / c, ratio[k] / c, px[k] / c, ms[k] / c } }' \
  "$CSV" >"$OUT/curve.md"

# The plot: the size series (default split and envelope) against entries on a log axis.
awk -F, 'NR > 1 && $2 == 25 && $4 == 60 && $5 == 180 && $19 == 1 {
    mm[$1] += $12; px[$1] += $16; c[$1]++; cpu[$1] = $6 }
  END { for (n in c) printf "%d %.2f %.2f %.1f\n", n, mm[n] / c[n], px[n] / c[n], cpu[n] }' "$CSV" |
  sort -n >"$OUT/curve.dat"
# Other sampling seeds at the default split: how far the luck of the sample moves a point.
awk -F, 'NR > 1 && $2 == 25 && $4 == 60 && $5 == 180 && $19 != 1 { k = $1 " " $19; mm[k] += $12; c[k]++ }
  END { for (k in c) { split(k, a, " "); printf "%d %.2f\n", a[1], mm[k] / c[k] } }' "$CSV" | sort -n >"$OUT/seeds.dat"
[ -s "$OUT/seeds.dat" ] || echo "nan nan" >"$OUT/seeds.dat"
gnuplot <<EOF
set terminal pngcairo size 900,560 font "DejaVu Sans,11"
set output "$OUT/curve.png"
set title "Default database: mean joint error and build time vs entries (5 sequences, $FRAMES frames, seed $SEED)"
set logscale x 2
set xlabel "database entries (25 orientations per articulation)"
set ylabel "mean root-relative joint error (mm), 2-D error (px)"
set y2label "build time, one core (CPU s)"
set ytics nomirror
set y2tics
set yrange [0:*]
set y2range [0:*]
set grid
set key top center
set offsets graph 0.05, graph 0.05, 0, 0
plot "$OUT/curve.dat" using 1:2:xtic(1) with linespoints lw 2 pt 7 title "joint error (mm)", \
     "" using 1:3 with linespoints lw 2 pt 5 title "2-D error (px)", \
     "" using 1:4 axes x1y2 with linespoints lw 2 pt 9 dt 2 title "build time (s, right axis)", \
     "$OUT/seeds.dat" using 1:2 with points pt 6 ps 1.5 lc rgb "#9400d3" title "joint error, another sampling seed"
EOF
rm -f "$OUT/curve.dat" "$OUT/seeds.dat"

LOAD_AFTER=$(cut -d' ' -f1-3 /proc/loadavg)
{
  echo "Measured $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$ROOT" rev-parse --short HEAD)," \
       "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) vCPUs shared with other builds" \
       "(load before $LOAD_BEFORE, after $LOAD_AFTER); CMake ${BUILD_TYPE:-(build type unknown)}. Build: \`chromocap db build --threads 1 -n N" \
       "--orientations O --max-tilt T --max-roll R\` under \`nice -n $NICE\`; CPU = user + system seconds." \
       "Accuracy: \`chromocap evaluate --db DB --frames $FRAMES --seed $SEED\`; cells are mean root-relative joint" \
       "error in mm (ratio to the mean-pose baseline; * = glove lost in some frames); lookup ms is the median §4.2 lookup time per frame" \
       "(wall time on the loaded machine: a rough guide only)."
  echo
  cat "$OUT/curve.md"
} >"$OUT/curve.md.new"
mv "$OUT/curve.md.new" "$OUT/curve.md"

if [ -n "$RESULTS" ] && grep -q '<!-- db-curve:begin -->' "$RESULTS"; then
  awk -v table="$OUT/curve.md" '
    /<!-- db-curve:begin -->/ { print; while ((getline l < table) > 0) print l; skip = 1; next }
    /<!-- db-curve:end -->/ { skip = 0 }
    !skip' "$RESULTS" >"$RESULTS.new"
  mv "$RESULTS.new" "$RESULTS"
  say "updated $RESULTS"
fi
say "wrote $CSV, $OUT/curve.md, $OUT/curve.png"
