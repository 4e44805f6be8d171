#!/usr/bin/env bash
# Subspace edits against known answers (issue 16, point 1; docs/subspace.md, "Edit quality"):
# `appear subspace evaluate` on two real classes of the samples, the fish (8, one pose: the
# lobster, seahorse and shrimp left out) and round fruit (12: apples, apricots, oranges, a lemon,
# a pomegranate), each member held out in turn. Run twice per class: as the edit was before
# issue 16 (--projection --subspace-only: the subspace's projection replaces the image, the
# thesis's literal transfer) and as it is now (the change the edit asks for, then the strokes and
# moves honoured), so the table shows what the fix did.
# Usage: edit_quality_bench.sh APPEAR OUT_DIR [quick]
#   Writes OUT_DIR/edit_quality_<class>_<variant>.csv (the summaries), edit_quality.csv (all of
#   them in one table) and OUT_DIR/edit_quality_<class>/worst-{colour,shape}.png.
#   quick: the fish only, as the edit is now.
set -euo pipefail
appear=$1 out=$2 quick=${3:-}
samples=${APPEAR_SAMPLES:-$HOME/.cache/appear/samples}
food=$(dirname "$(dirname "$(find "$samples" -name apple_red.png | head -1)")")
[[ -d "$food/fruit" ]] || { echo "edit quality bench: the tuxpaint samples are not fetched, skipped"; exit 0; }
animals=$(dirname "$food")/animals
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
find "$animals/fish" -maxdepth 1 -name '*.png' | grep -v -E '/(lobster|seahorse|shrimp)\.png$' | sort >"$work/fish.txt"
for f in apple_fuji apple_granny_smith apple_green apple_red apple_sierra_beauty Apricot_whole \
  apricot orange orange_seville mandarine lemon pomegranate; do
  echo "$food/fruit/$f.png"
done >"$work/fruit.txt"
classes=(fish fruit) variants=(before after)
[[ "$quick" == quick ]] && classes=(fish) variants=(after)
echo "class,variant,kind,method,tasks,delta_e_median,delta_e_p90,stroke_delta_e_median,implausible_mean,alpha_iou_median,outside_changed,deformation_median,wins" >"$out/edit_quality.csv"
for c in "${classes[@]}"; do
  for v in "${variants[@]}"; do
    flags=(); [[ "$v" == before ]] && flags=(--projection --subspace-only)
    dir="$out/edit_quality_$c"; [[ "$v" == before ]] && dir="$work/$c-before"
    echo "edit quality bench: $c, $v ($(wc -l <"$work/$c.txt") members)"
    "$appear" subspace evaluate "@$work/$c.txt" --out-dir "$dir" "${flags[@]}" --json >"$work/$c-$v.json"
    cp "$dir/edit-summary.csv" "$out/edit_quality_${c}_$v.csv"
    tail -n +2 "$dir/edit-summary.csv" | sed "s/^/$c,$v,/" >>"$out/edit_quality.csv"
  done
done
python3 - "$out/edit_quality.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(f"{'class':<6} {'variant':<7} {'kind':<6} {'method':<22} {'ΔE00 med':>9} {'p90':>6} "
      f"{'stroke':>7} {'implaus.':>8} {'IoU':>6} {'wins':>5}")
for r in rows:
    print(f"{r['class']:<6} {r['variant']:<7} {r['kind']:<6} {r['method']:<22} "
          f"{float(r['delta_e_median']):>9.2f} {float(r['delta_e_p90']):>6.2f} "
          f"{r['stroke_delta_e_median']:>7} {100 * float(r['implausible_mean']):>7.1f}% "
          f"{float(r['alpha_iou_median']):>6.3f} {r['wins']:>5}")
PY
