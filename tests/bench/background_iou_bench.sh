#!/usr/bin/env bash
# Background removal against true masks (issue 16, point 3, the measurement before any change):
# the samples' fruit cut-outs, whose alpha is the true mask, composited over real photographs
# (Blender's studio-light worlds, tone-mapped, and opencv's baboon and butterfly) at two scales
# and positions; `appear manifold build --mask background --masks-out` finds each composite's
# mask, and its IoU with the true one is reported, with the share of the image it keeps. The
# even-numbered cut-outs are the set a method may be tuned on, the odd-numbered are held out.
# The baseline on the same composites: OpenCV's GrabCut (Debian's python3-opencv, installed by
# `scripts/deps --bench`), initialised from the border: everything but a frame of 4% of each side
# may be foreground, 5 iterations; skipped, and said so, where cv2 is missing.
# Usage: background_iou_bench.sh APPEAR OUT_DIR       Writes OUT_DIR/background_iou.csv.
set -euo pipefail
appear=$1 out=$2
samples=${APPEAR_SAMPLES:-$HOME/.cache/appear/samples}
dir=$(dirname "$(find "$samples" -name apple_red.png | head -1)")
[[ -d "$dir" && "$dir" != "." ]] || { echo "background iou bench: the fruit samples are not fetched, skipped"; exit 0; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bg" "$work/comp" "$work/truth" "$work/masks"
mapfile -t worlds < <(find "$samples" -path '*studiolights/world/*.exr' | sort)
mapfile -t photos < <(find "$samples" \( -name baboon.jpg -o -name butterfly.jpg \) | sort)
b=0
for w in "${worlds[@]}"; do
  oiiotool "$w" --resize 512x256 --colorconvert linear sRGB --ch R,G,B -d uint8 -o "$work/bg/$b.png"; b=$((b + 1))
done
for p in "${photos[@]}"; do
  oiiotool "$p" --resize 512x256 --ch R,G,B -d uint8 -o "$work/bg/$b.png"; b=$((b + 1))
done
((b > 0)) || { echo "background iou bench: no background photographs, skipped"; exit 0; }
mapfile -t fruits < <(find "$dir" -maxdepth 1 -name '*.png' | sort)
n=0
for ((i = 0; i < ${#fruits[@]}; ++i)); do
  set_name=$([[ $((i % 2)) == 0 ]] && echo tune || echo held-out)
  for k in 0 1; do
    bg=$(((2 * i + k) % b))
    height=$((k == 0 ? 96 : 192)) x=$((40 + 150 * k + 7 * i % 100)) y=$((k == 0 ? 120 : 40))
    name="$set_name-$n"
    oiiotool "${fruits[$i]}" --resize "0x$height" --origin "+$x+$y" -o "$work/fg.exr"
    oiiotool "$work/bg/$bg.png" --ch R,G,B,A=1.0 "$work/fg.exr" --swap --over --crop 512x256+0+0 \
      --ch R,G,B -d uint8 -o "$work/comp/$name.png"
    oiiotool "$work/fg.exr" --ch A --fullsize 512x256+0+0 --crop 512x256+0+0 -d uint8 -o "$work/truth/$name.png"
    n=$((n + 1))
  done
done
"$appear" --quiet manifold build "$work/comp" --class composites --mask background \
  --masks-out "$work/masks" -o "$work/x.cmf" >/dev/null 2>&1 || true
mkdir -p "$work/grabcut"
methods=(appear)
if /usr/bin/python3 -c "import cv2" 2>/dev/null; then
  /usr/bin/python3 - "$work/comp" "$work/grabcut" <<'PY'
import os, sys
import cv2
import numpy as np
src, dst = sys.argv[1], sys.argv[2]
for name in sorted(os.listdir(src)):
    img = cv2.imread(os.path.join(src, name))
    h, w = img.shape[:2]
    mx, my = max(1, round(0.04 * w)), max(1, round(0.04 * h))
    mask = np.zeros((h, w), np.uint8)
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(1)
    cv2.grabCut(img, mask, (mx, my, w - 2 * mx, h - 2 * my), bgd, fgd, 5, cv2.GC_INIT_WITH_RECT)
    keep = np.where((mask == cv2.GC_FGD) | (mask == cv2.GC_PR_FGD), 255, 0).astype(np.uint8)
    cv2.imwrite(os.path.join(dst, os.path.splitext(name)[0] + ".mask.png"), keep)
PY
  methods+=(grabcut)
else
  echo "background iou bench: python3-opencv is missing (scripts/deps --bench), GrabCut skipped"
fi
avg() { oiiotool "$@" --printstats 2>/dev/null | sed -n 's/.*Stats Avg: \([0-9.e+-]*\).*/\1/p' | head -1; }
binary() { oiiotool "$1" --subc 0.5 --mulc 1000 --clamp:min=0:max=1 -o "$2"; }
echo "composite,set,method,iou,kept_share,true_share" >"$out/background_iou.csv"
for c in "$work"/comp/*.png; do
  name=$(basename "$c" .png)
  binary "$work/truth/$name.png" "$work/t.exr"
  for method in "${methods[@]}"; do
    masks="$work/masks"; [[ "$method" == grabcut ]] && masks="$work/grabcut"
    if [[ -f "$masks/$name.mask.png" ]]; then binary "$masks/$name.mask.png" "$work/p.exr"
    else oiiotool --pattern constant:color=0 512x256 1 -o "$work/p.exr"; fi
    inter=$(avg "$work/p.exr" "$work/t.exr" --mul) union=$(avg "$work/p.exr" "$work/t.exr" --max)
    kept=$(avg "$work/p.exr") truth=$(avg "$work/t.exr")
    python3 -c "print('$name,${name%-*},$method,%.4f,%.4f,%.4f' % ($inter / max($union, 1e-9), $kept, $truth))" >>"$out/background_iou.csv"
  done
done
# The worst decile of each method and half as pictures: composite | true mask | the method's.
rm -rf "$out/background_iou_worst"; mkdir -p "$out/background_iou_worst"
python3 - "$out/background_iou.csv" <<'PY' | while read -r method name; do
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for m in sorted({r["method"] for r in rows}):
    for s in ("tune", "held-out"):
        got = sorted((float(r["iou"]), r["composite"]) for r in rows if r["method"] == m and r["set"] == s)
        for _, name in got[: max(1, len(got) // 10)]:
            print(m, name)
PY
  masks="$work/masks"; [[ "$method" == grabcut ]] && masks="$work/grabcut"
  mask="$masks/$name.mask.png"; [[ -f "$mask" ]] || { oiiotool --pattern constant:color=0 512x256 1 -d uint8 -o "$work/empty.png"; mask="$work/empty.png"; }
  oiiotool "$work/comp/$name.png" "$work/truth/$name.png" --ch 0,0,0 "$mask" --ch 0,0,0 --mosaic:pad=4 3x1 \
    -d uint8 -o "$out/background_iou_worst/$method-$name.png"
done
python3 - "$out/background_iou.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for m in sorted({r["method"] for r in rows}):
    for s in ("tune", "held-out"):
        iou = sorted(float(r["iou"]) for r in rows if r["set"] == s and r["method"] == m)
        kept = [float(r["kept_share"]) for r in rows if r["set"] == s and r["method"] == m]
        if not iou:
            continue
        decile = iou[: max(1, len(iou) // 10)]
        print("background iou, %s (%s, %d composites): median IoU %.3f, worst decile %.3f (mean of"
              " its %d), median share kept %.2f" % (m, s, len(iou), statistics.median(iou),
                                                    statistics.mean(decile), len(decile),
                                                    statistics.median(kept)))
PY
