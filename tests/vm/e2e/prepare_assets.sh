#!/bin/bash
# Host side of the end-to-end VM test, run by CTest before the VM boots (fixture
# vm_end_to_end_assets): a small pose database, the colour model fitted on simulated frames,
# and simulated glove frames with their ground truth — everything the guest would otherwise
# compute slowly under TCG.
# Args: <chromocap CLI> <output dir>
set -euo pipefail
cli=$1 out=$2
mkdir -p "$out"
db=$out/e2e.chromodb
# The database depends only on the builder (fixed seed): rebuild when the CLI is newer or the
# file is refused (e.g. after a database format change).
if [ ! -f "$db" ] || [ "$cli" -nt "$db" ] || ! "$cli" db info "$db" > /dev/null 2>&1; then
  "$cli" db build -q -n 3000 --seed 3 -o "$db"
fi
"$cli" colours fit-sim -o "$out/colours.txt" > /dev/null
# Three seconds of the whole-hand "rigid" sequence (the tracker's best case, docs/RESULTS.md),
# every third frame kept: 30 frames across the whole motion. Also rebuilt only when stale.
if [ ! -f "$out/frames/truth.jsonl" ] || [ "$cli" -nt "$out/frames/truth.jsonl" ]; then
  rm -rf "$out/all" "$out/frames" "$out/frames.tmp"
  "$cli" simulate -o "$out/all" --sequence rigid --frames 90 --seed 5 > /dev/null
  mkdir -p "$out/frames.tmp"
  for i in $(seq 0 3 89); do
    mv "$out/all/$(printf 'frame-%05d.png' "$i")" "$out/frames.tmp/"
    sed -n "$((i + 1))p" "$out/all/truth.jsonl" >> "$out/frames.tmp/truth.jsonl"
  done
  rm -rf "$out/all"
  mv "$out/frames.tmp" "$out/frames"  # last: a half-written set is never reused
fi
echo "e2e assets in $out: $("$cli" db info "$db" | awk '/entries/ {print $2}') database entries, $(ls "$out/frames" | grep -c png) frames"
