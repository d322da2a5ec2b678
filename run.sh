#!/usr/bin/env bash
# The main job: installs what is missing, builds, makes the default pose database once, and runs
# the appliance. With no camera attached it tracks the built-in synthetic glove sequence, prints
# per-frame accuracy and timing, and writes out/demo.png (six frames cropped around the glove:
# truth | tracked hand | classified colours) and out/demo.mp4 (every frame with the tracked hand;
# about 0.3 s of the run). Extra arguments go to chromocapd (see --help).
set -euo pipefail
cd "$(dirname "$0")"
tools/install-deps.sh
cmake --preset host-relwithdebinfo >/dev/null
cmake --build --preset host-relwithdebinfo --target chromocap chromocapd
bin=build/host-relwithdebinfo
# 20,000 entries: the knee of the measured curve (docs/RESULTS.md, tools/bench/db_curve.sh):
# 5-10k are 2-3 mm worse, 40k and 80k no better than a second 20k sample, at 2.6x / 6.2x the
# build time.
entries=${CHROMOCAP_DEMO_ENTRIES:-20000}
db=$bin/data/default-$entries.chromodb
mkdir -p "$bin/data" out
if ! "$bin/tools/chromocap/chromocap" db info "$db" >/dev/null 2>&1; then
  echo "== building the default pose database ($entries entries, once)"
  "$bin/tools/chromocap/chromocap" db build -n "$entries" -o "$db"
fi
exec "$bin/firmware/chromocapd" --db "$db" --frames "${CHROMOCAP_DEMO_FRAMES:-90}" --strip out/demo.png --overlay out/demo.mp4 "$@"
