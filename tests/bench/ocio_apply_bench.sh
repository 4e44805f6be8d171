#!/usr/bin/env bash
# `appear ocio apply --quality table` against stock `ocioconvert` applying the same look baked by
# `appear ocio bake`, as whole processes on one 12 Mpixel half-float EXR (OpenCV's baboon resized
# to 4000x3000 with the real oiiotool), for the fruit PROJECT look (strength 0.7) of a 1D and a
# 2D manifold. Alternating runs, medians; "first" runs (3 of each, median) start after dropping
# the page cache where that is allowed (root), so they are cold for both tools, and start with an
# empty look-node cache for appear; repeat runs take the nodes earlier runs kept (and, for
# comparison, a third column repeats appear with --no-cache).
# Usage: ocio_apply_bench.sh APPEAR OUT_DIR [RUNS]    Writes OUT_DIR/ocio_apply.csv.
set -euo pipefail
appear=$1 out=$2 runs=${3:-5}
command -v ocioconvert >/dev/null || { echo "ocio apply bench: ocioconvert missing, skipped"; exit 0; }
samples=${APPEAR_SAMPLES:-$HOME/.cache/appear/samples}
src=$(find "$samples" -name baboon.jpg | head -1)
fruit=$(find "$samples" -path '*stamps/food/fruit' -type d | head -1)
[[ -n "$src" && -n "$fruit" ]] || { echo "ocio apply bench: samples not fetched, skipped"; exit 0; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
export APPEAR_CACHE_DIR="$work/cache"
oiiotool "$src" --resize 4000x3000 --colorconvert sRGB linear -d half -o "$work/big.exr"
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
ms_of() { local s e; s=$(date +%s%N); "$@" >/dev/null 2>&1; e=$(date +%s%N); echo $(( (e - s) / 1000000 )); }
cold() { rm -rf "$APPEAR_CACHE_DIR"; sync; echo 3 >/proc/sys/vm/drop_caches 2>/dev/null || true; }
echo "manifold,tool,first_ms,repeat_median_ms,bake_ms,repeat_no_cache_median_ms" >"$out/ocio_apply.csv"
for dim in 1 2; do
  "$appear" manifold build "$fruit" --class fruit --dim $dim --method som -o "$work/f$dim.cmf" >/dev/null 2>&1
  mkdir -p "$work/looks$dim"
  bake=$(ms_of "$appear" ocio bake "$work/f$dim.cmf" --strength 0.7 --out-dir "$work/looks$dim")
  stock=(env OCIO="$work/looks$dim/config.ocio" ocioconvert "$work/big.exr" "Linear Rec.709" "$work/stock.exr" fruit_project)
  ours=("$appear" ocio apply "$work/f$dim.cmf" "$work/big.exr" --strength 0.7 --quality table --type half -o "$work/ours.exr")
  sf=() of=()
  for ((r = 0; r < 3; ++r)); do
    cold; sf+=("$(ms_of "${stock[@]}")")
    cold; of+=("$(ms_of "${ours[@]}")")
  done
  stockFirst=$(printf '%s\n' "${sf[@]}" | median) oursFirst=$(printf '%s\n' "${of[@]}" | median)
  st=() ou=() nc=()
  for ((r = 0; r < runs; ++r)); do
    st+=("$(ms_of "${stock[@]}")") ou+=("$(ms_of "${ours[@]}")") nc+=("$(ms_of "${ours[@]}" --no-cache)")
  done
  sm=$(printf '%s\n' "${st[@]}" | median) om=$(printf '%s\n' "${ou[@]}" | median)
  nm=$(printf '%s\n' "${nc[@]}" | median)
  echo "${dim}D,ocioconvert,$stockFirst,$sm,$bake," >>"$out/ocio_apply.csv"
  echo "${dim}D,appear,$oursFirst,$om,$bake,$nm" >>"$out/ocio_apply.csv"
  printf 'ocio bake, %dD fruit look, 65^3: %d ms (whole process)\n' "$dim" "$bake"
  printf 'ocio apply, %dD fruit look, 12 Mpixel EXR: first run stock %d ms, appear %d ms (%.2fx); repeat medians stock %d ms, appear %d ms (%.2fx)\n' \
    "$dim" "$stockFirst" "$oursFirst" "$(awk "BEGIN {print $oursFirst / $stockFirst}")" "$sm" "$om" "$(awk "BEGIN {print $om / $sm}")"
done
