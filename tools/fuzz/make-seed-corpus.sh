#!/usr/bin/env bash
# make-seed-corpus.sh <chromocap CLI>: (re)writes fuzz/corpus/<target>/ seeds — plain ones with
# make_seed_corpus.py, a 12-entry database with codes and a fitted colour model with the CLI,
# the shipped garment and config from deploy/, and MJPEG frames (two JPEGs Debian ships, and
# cut-offs of them). Regression inputs that fuzzing found are added by hand beside them and
# never rewritten here.
set -euo pipefail
cli=${1:?usage: make-seed-corpus.sh path/to/chromocap}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
corpus=$root/fuzz/corpus
python3 "$here/make_seed_corpus.py" "$corpus"
mkdir -p "$corpus"/{database,garment,colour_model,appliance_config,mjpeg}
"$cli" db build -q -n 12 --seed 4 -o "$corpus/database/db-12-codes.chromodb"
"$cli" db build -q -n 6 --seed 5 --code-bits 0 -o "$corpus/database/db-6-nocodes.chromodb"
"$cli" colours fit-sim -o "$corpus/colour_model/fit-sim.txt" > /dev/null
python3 "$here/make_seed_corpus.py" "$corpus" "$corpus/database/db-6-nocodes.chromodb"
cp "$root/deploy/garments/glove20.garment" "$corpus/garment/glove20.garment"
cp "$root/deploy/chromocapd.conf" "$corpus/appliance_config/chromocapd.conf"
for j in /usr/share/doc/nodejs/thin-white-stripe.jpg /usr/share/doc/nodejs/full-white-stripe.jpg; do
  [ -f "$j" ] || continue
  b=$(basename "$j" .jpg)
  cp "$j" "$corpus/mjpeg/$b.jpg"
  head -c 2000 "$j" > "$corpus/mjpeg/$b-cut.jpg"
done
echo "seed corpora in $corpus: $(find "$corpus" -type f | wc -l) files"
