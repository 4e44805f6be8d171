#!/usr/bin/env bash
# What a user would keep instead of an .apc (issue 16, point 2, measured before any change):
# bytes and bits per pixel of `appear compress` at its defaults and with 8-bit lightness, next to
# raw 8-bit RGB, PNG, and JPEG and WebP written by the stock oiiotool at two qualities, each with
# the mean CIEDE2000 of its round trip against the original (`appear diff`, opaque pixels).
# Inputs: the samples' fruit photographs; a fruit manifold learnt from the even-numbered ones
# codes the odd-numbered ones (held out), each composited over a neutral grey at 512x512.
# Usage: compress_size_bench.sh APPEAR OUT_DIR [COUNT]    Writes OUT_DIR/compress_size.csv.
set -euo pipefail
appear=$1 out=$2 count=${3:-6}
dir=$(dirname "$(find "${APPEAR_SAMPLES:-$HOME/.cache/appear/samples}" -name apple_red.png | head -1)")
[[ -d "$dir" && "$dir" != "." ]] || { echo "compress size bench: the fruit samples are not fetched, skipped"; exit 0; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir -p "$work/train" "$work/test"
mapfile -t fruits < <(find "$dir" -maxdepth 1 -name '*.png' | sort)
for ((i = 0; i < ${#fruits[@]}; ++i)); do
  if ((i % 2 == 0)); then cp "${fruits[$i]}" "$work/train/"; fi
done
"$appear" manifold build "$work/train" --class fruit --dim 1 -o "$work/fruit.cmf" >/dev/null
n=0
for ((i = 1; i < ${#fruits[@]} && n < count; i += 2, ++n)); do
  name=$(basename "${fruits[$i]}" .png)
  oiiotool "${fruits[$i]}" --resize 512x512 --pattern constant:color=0.5,0.5,0.5,1 512x512 4 --over \
    --ch R,G,B -d uint8 -o "$work/test/$name.png"
done
mean_de() { "$appear" diff "$1" "$2" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['delta_e00']['mean'])"; }
echo "image,coder,bytes,bits_per_pixel,mean_delta_e2000" >"$out/compress_size.csv"
row() {  # image coder file decoded
  local bytes; bytes=$(stat -c %s "$3")
  printf '%s,%s,%d,%.3f,%s\n' "$1" "$2" "$bytes" "$(awk "BEGIN {print $bytes * 8 / (512 * 512)}")" \
    "$(mean_de "$work/test/$1.png" "$4")" >>"$out/compress_size.csv"
}
for f in "$work"/test/*.png; do
  name=$(basename "$f" .png)
  printf '%s,raw RGB,%d,24.000,0\n' "$name" $((512 * 512 * 3)) >>"$out/compress_size.csv"
  row "$name" "PNG" "$f" "$f"
  for q in 90 75; do
    oiiotool "$f" --compression "jpeg:$q" -o "$work/$name.q$q.jpg"
    row "$name" "JPEG q$q" "$work/$name.q$q.jpg" "$work/$name.q$q.jpg"
    oiiotool "$f" --compression "webp:$q" -o "$work/$name.q$q.webp"
    oiiotool "$work/$name.q$q.webp" -o "$work/$name.q$q.webp.png"
    row "$name" "WebP q$q" "$work/$name.q$q.webp" "$work/$name.q$q.webp.png"
  done
  "$appear" --quiet compress "$f" --class "$work/fruit.cmf" -o "$work/$name.apc" >/dev/null
  "$appear" --quiet decompress "$work/$name.apc" -o "$work/$name.apc.png" >/dev/null
  row "$name" ".apc defaults" "$work/$name.apc" "$work/$name.apc.png"
  "$appear" --quiet compress "$f" --class "$work/fruit.cmf" --lightness-bits 8 -o "$work/$name.l8.apc" >/dev/null
  "$appear" --quiet decompress "$work/$name.l8.apc" -o "$work/$name.l8.apc.png" >/dev/null
  row "$name" ".apc 8-bit L" "$work/$name.l8.apc" "$work/$name.l8.apc.png"
done
python3 - "$out/compress_size.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
coders = list(dict.fromkeys(r["coder"] for r in rows))
print("compress size: medians over %d held-out photographs, 512x512" % len({r["image"] for r in rows}))
for c in coders:
    rs = [r for r in rows if r["coder"] == c]
    print("  %-14s %9.0f bytes  %6.2f bpp  mean dE00 %.2f" % (c, statistics.median(float(r["bytes"]) for r in rs),
          statistics.median(float(r["bits_per_pixel"]) for r in rs),
          statistics.median(float(r["mean_delta_e2000"]) for r in rs)))
PY
