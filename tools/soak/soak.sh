#!/usr/bin/env bash
# The soak (issue 10 point 7): the real chromocapd on a looping recording for many frames, with
# its RSS, open file descriptors and `--stats` fps / drops / latency sampled into a CSV, and a
# plot of the three over frames. docs/RESULTS.md "Soak" has the numbers of the long run.
#
#   tools/soak/soak.sh --chromocapd build/host-release/firmware/chromocapd \
#       --db /work/dbs/db20k.chromodb --frames 1000000 --out /tmp/soak
#
# The recording is made first by the same chromocapd (--source sim:medley --record), 640x480,
# unless --recording names one; --record-codec raw makes it uncompressed (replaying it then costs
# no inflate, so the run measures the tracker and the daemon rather than zlib). Poses go to a
# JSON-lines sink (--sink, default json:/dev/null). --pace FPS releases the frames at that rate
# (chromocapd --pace; without it a fast source is read as fast as it goes, the surplus dropped).
# With --check, the script fails unless RSS and the fd count stay flat: after the warm-up (the
# first fifth of the samples) RSS may grow by at most --rss-tolerance-kb and the fd count not at
# all — the short form ctest runs (chromocapd_soak_short, tests/firmware). --replot redoes the summary and the
# plot from the CSV already in --out (e.g. of a run stopped early).
set -euo pipefail

chromocapd="" db="" frames=1000000 out="" recording="" sink="json:/dev/null"
every=5 record_frames=300 record_codec=deflate pace=0 sequence=medley check=0 rss_tol_kb=2048 plot=1 replot=0
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [[ $# -gt 0 ]]; do
  case $1 in
    --chromocapd) chromocapd=$2; shift 2 ;;
    --db) db=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --recording) recording=$2; shift 2 ;;
    --record-frames) record_frames=$2; shift 2 ;;
    --record-codec) record_codec=$2; shift 2 ;;
    --sequence) sequence=$2; shift 2 ;;
    --sink) sink=$2; shift 2 ;;
    --pace) pace=$2; shift 2 ;;
    --every) every=$2; shift 2 ;;
    --check) check=1; shift ;;
    --rss-tolerance-kb) rss_tol_kb=$2; shift 2 ;;
    --no-plot) plot=0; shift ;;
    --replot) replot=1; shift ;;
    -h|--help) usage ;;
    *) echo "soak: unknown argument '$1'" >&2; usage ;;
  esac
done
[[ -n $out ]] || { echo "soak: --out DIR is required" >&2; exit 2; }
csv=$out/soak.csv log=$out/chromocapd.log

# The summary: first / last RSS, fd range, latency per tenth of the run.
summarise() {
  awk -F, -v tol="$rss_tol_kb" -v check="$check" '
    function median(v, c,   i, j, x) {  # insertion sort (mawk has no asort)
      for (i = 2; i <= c; ++i) { x = v[i]; for (j = i - 1; j >= 1 && v[j] > x; --j) v[j + 1] = v[j]; v[j + 1] = x }
      return v[int((c + 1) / 2)]
    }
    NR > 1 { ++n; t[n] = $1; f[n] = $2; r[n] = $3; d[n] = $4; p50[n] = $8; p99[n] = $9; fps[n] = $5; drop = $7 }
    END {
      if (n < 5) { print "soak: only " n " samples; run longer" > "/dev/stderr"; exit 1 }
      w = int(n / 5); if (w < 1) w = 1
      base = 0; for (i = w + 1; i <= n; ++i) if (r[i] > base) base = r[i]
      minfd = 1e9; maxfd = 0; for (i = 1; i <= n; ++i) { if (d[i] < minfd) minfd = d[i]; if (d[i] > maxfd) maxfd = d[i] }
      printf "soak: %d samples, %d frames in %.0f s; RSS %d kB first, %d kB at the end of warm-up, %d kB last, %d kB max after it; fds %d..%d; %d frames dropped by the latest-frame exchange\n", n, f[n], t[n], r[1], r[w], r[n], base, minfd, maxfd, drop
      print "soak: window (samples), frames, fps median, latency p50 median, p99 max (ms)"
      for (k = 0; k < 10; ++k) {
        a = int(k * n / 10) + 1; b = int((k + 1) * n / 10); if (b < a) continue
        m = 0; q = 0; s = 0; cnt = 0
        for (i = a; i <= b; ++i) { v50[++cnt] = p50[i]; vf[cnt] = fps[i]; if (p99[i] > q) q = p99[i] }
        printf "soak:   %2d (%d-%d)  %8d-%8d  %5.1f  %6.2f  %6.2f\n", k + 1, a, b, f[a], f[b], median(vf, cnt), median(v50, cnt), q
      }
      if (check) {
        bad = 0
        for (i = w + 1; i <= n; ++i) {
          if (r[i] > r[w] + tol) { printf "soak: RSS grew to %d kB at sample %d (after warm-up %d kB, tolerance %d kB)\n", r[i], i, r[w], tol > "/dev/stderr"; bad = 1; break }
          if (d[i] != d[w]) { printf "soak: fd count %d at sample %d, %d after warm-up\n", d[i], i, d[w] > "/dev/stderr"; bad = 1; break }
        }
        if (bad) exit 1
        print "soak: RSS and fds flat (tolerance " tol " kB)"
      }
    }' "$csv" | tee "$out/summary.txt"
}

# RSS, fds and latency over frames tracked, one panel each (gnuplot).
plot() {
  if command -v gnuplot >/dev/null; then
  gnuplot <<EOF
set terminal pngcairo size 1100,820 font "sans,10"
set output "$out/soak.png"
set datafile separator ","
set key autotitle columnhead
set multiplot layout 3,1 title "chromocapd soak: looping 640x480 recording, $(basename "$db")"
set format x "%.1s%c"
set grid
set ylabel "RSS (MiB)"
plot "$csv" using 2:(\$3/1024) with lines lw 2 title "RSS"
set ylabel "open fds"
set yrange [0:*]
set offsets 0, 0, 2, 0
plot "$csv" using 2:4 with steps lw 2 title "fds"
set yrange [*:*]
set offsets 0, 0, 0, 0
set ylabel "latency (ms)"
set xlabel "frames tracked"
set logscale y
plot "$csv" using 2:8 with lines title "p50 (per window)", "$csv" using 2:9 with lines title "p99 (per window)"
unset multiplot
EOF
  echo "soak: plot $out/soak.png"
fi
}

if (( replot )); then
  [[ -s $csv ]] || { echo "soak: --replot: no $csv" >&2; exit 2; }
  summarise
  (( plot )) && plot
  exit 0
fi
[[ -x $chromocapd ]] || { echo "soak: --chromocapd '$chromocapd' is not an executable" >&2; exit 2; }
[[ -r $db ]] || { echo "soak: --db '$db' is not a readable pose database" >&2; exit 2; }
mkdir -p "$out"

if [[ -z $recording ]]; then
  recording=$out/$sequence-$record_frames-$record_codec.ccrec
  if [[ ! -s $recording ]]; then
    echo "soak: recording $record_frames frames of sim:$sequence to $recording"
    "$chromocapd" --db "$db" --source "sim:$sequence" --frames "$record_frames" \
      --record "$recording" --record-codec "$record_codec" --sink json:/dev/null >"$out/record.log" 2>&1 ||
      { echo "soak: recording failed:" >&2; tail -5 "$out/record.log" >&2; exit 1; }
  fi
fi

echo "soak: chromocapd on recording:$recording?loop=1 for $frames frames; samples every ${every}s in $csv"
start=$(date +%s%N)
"$chromocapd" --db "$db" --source "recording:$recording?loop=1" --frames "$frames" \
  --sink "$sink" --pace "$pace" --stats-every "$every" >"$log" 2>&1 &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT INT TERM

echo "seconds,frames,rss_kb,fds,fps,dropped_window,dropped_total,latency_p50_ms,latency_p99_ms,latency_max_ms,track_ms" >"$csv"
seen=0
# One row per --stats line (chromocapd prints one every $every seconds), with RSS and fds read
# from /proc at that moment.
sample() {
  local lines n line rss fds now
  lines=$(grep -c '^chromocapd: stats:' "$log" || true)
  while (( seen < lines )); do
    seen=$((seen + 1))
    line=$(grep '^chromocapd: stats:' "$log" | sed -n "${seen}p")
    rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo "")
    [[ -n $rss ]] || return 0
    # The daemon may exit between the two reads; under pipefail a failed ls would end the script.
    fds=$( { ls "/proc/$pid/fd" 2>/dev/null || true; } | wc -l)
    kill -0 "$pid" 2>/dev/null || return 0
    now=$(( $(date +%s%N) - start ))
    echo "$line" | awk -v t="$now" -v rss="$rss" -v fds="$fds" '{
      for (i = 1; i <= NF; ++i) {
        if ($(i+1) == "fps,") fps = $i
        if ($(i+1) == "dropped" && $(i+2) ~ /^\(/) { win = $i; tot = substr($(i+2), 2) }
        if ($i == "p50") p50 = $(i+1)
        if ($i == "p99") p99 = $(i+1)
        if ($i == "max" && $(i+2) == "ms,") mx = $(i+1)
        if ($i == "total" && $(i+2) == "ms,") trk = $(i+1)
        if ($(i+1) == "frames" && $(i+2) ~ /^tracked,?$/) n = $i
      }
      printf "%.1f,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", t / 1e9, n, rss, fds, fps, win, tot, p50, p99, mx, trk
    }' >>"$csv"
  done
}
while kill -0 "$pid" 2>/dev/null; do
  sleep 1
  sample
done
trap - EXIT INT TERM
rc=0; wait "$pid" || rc=$?
echo "soak: chromocapd exited with $rc: $(tail -1 "$log")"
(( rc == 0 )) || exit 1

summarise
(( plot )) && plot
exit 0
