#!/usr/bin/env bash
# Acquisition throughput (issue 3's budget: 100 images of 1 MPixel in <= 5 s): makes 100
# 1024x1024 JPEGs from the baboon photo (flips, rotations, exposure changes) with the real
# oiiotool, then times `appear manifold histogram` over the folder, three runs, median; with
# the images' own pixels (--mask none), with the automatic background removal as shipped (the
# flood fill and the cut) and with the flood fill alone (--bg-refine 0), side by side.
# Usage: acquire_bench.sh APPEAR OUT_DIR [COUNT]    Writes OUT_DIR/acquire.csv.
set -euo pipefail
appear=$1 out=$2 count=${3:-100}
src=$(find "${APPEAR_SAMPLES:-$HOME/.cache/appear/samples}" -name baboon.jpg | head -1)
[[ -n "$src" ]] || { echo "acquire bench: baboon.jpg not fetched, skipped"; exit 0; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
oiiotool "$src" --resize 1024x1024 -o "$work/base.tif"
ops=("" "--flip" "--flop" "--rotate90" "--rotate180" "--rotate270" "--mulc 0.8" "--mulc 1.15" "--flip --mulc 0.9" "--flop --mulc 1.1")
for ((i = 0; i < count; ++i)); do
  op=${ops[$((i % ${#ops[@]}))]}
  # shellcheck disable=SC2086
  oiiotool "$work/base.tif" $op --addc "0.00$((i % 7))" -d uint8 -o "$work/img$(printf %03d $i).jpg"
done
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "mode,images,median_seconds" >"$out/acquire.csv"
for mode in none background background-flood; do
  args=(--mask "${mode%-flood}"); [[ "$mode" == background-flood ]] && args+=(--bg-refine 0)
  times=()
  for rep in 1 2 3; do
    s=$(date +%s%N)
    "$appear" manifold histogram "$work" "${args[@]}" -o "$work/h.cmh" >/dev/null
    e=$(date +%s%N)
    times+=("$(( (e - s) / 1000000 ))")
  done
  ms=$(printf '%s\n' "${times[@]}" | median)
  printf 'acquire: %d images of 1 MPixel, %s: median %d ms (runs: %s)\n' "$count" "${args[*]}" "$ms" "${times[*]}"
  echo "$mode,$count,$(awk "BEGIN {print $ms / 1000}")" >>"$out/acquire.csv"
done
