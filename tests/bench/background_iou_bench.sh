#!/usr/bin/env bash
# Background removal against true masks (issue 16, point 3): the samples' fruit cut-outs, whose
# alpha is the true mask, composited over real photographs (Blender's studio-light worlds,
# tone-mapped, and opencv's baboon and butterfly) at two scales and positions; `appear manifold
# build --mask background --masks-out` finds each composite's mask (as shipped: the flood fill
# and the cut; and with --bg-refine 0, the thesis's flood fill alone), and its IoU with the true
# one is reported, with the share of the image it keeps. The even-numbered cut-outs are the set
# a method may be tuned on, the odd-numbered are held out. The baseline on the same composites:
# OpenCV's GrabCut, initialised from the border: everything but a frame of 4% of each side may be
# foreground, 5 iterations. The masks are compared by Debian's python3-opencv and numpy
# (`scripts/deps --bench`); without them the bench says so and is skipped.
# Usage: background_iou_bench.sh APPEAR OUT_DIR       Writes OUT_DIR/background_iou.csv.
set -euo pipefail
appear=$1 out=$2
/usr/bin/python3 -c "import cv2, numpy" 2>/dev/null ||
  { echo "background iou bench: python3-opencv is missing (scripts/deps --bench), skipped"; exit 0; }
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
mkdir -p "$work/masks/appear" "$work/masks/appear-flood" "$work/masks/grabcut"
"$appear" --quiet manifold build "$work/comp" --class composites --mask background \
  --masks-out "$work/masks/appear" -o "$work/x.cmf" >/dev/null 2>&1 || true
"$appear" --quiet manifold build "$work/comp" --class composites --mask background --bg-refine 0 \
  --masks-out "$work/masks/appear-flood" -o "$work/x.cmf" >/dev/null 2>&1 || true
rm -rf "$out/background_iou_worst"; mkdir -p "$out/background_iou_worst"
/usr/bin/python3 - "$work" "$out" <<'PY'
import csv, os, statistics, sys
import cv2
import numpy as np
work, out = sys.argv[1], sys.argv[2]
names = sorted(os.path.splitext(n)[0] for n in os.listdir(os.path.join(work, "comp")))
# The baseline: OpenCV's GrabCut from the border (rect = all but a 4% frame), seeded.
for name in names:
    img = cv2.imread(os.path.join(work, "comp", name + ".png"))
    h, w = img.shape[:2]
    mx, my = max(1, round(0.04 * w)), max(1, round(0.04 * h))
    mask = np.zeros((h, w), np.uint8)
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(1)
    cv2.grabCut(img, mask, (mx, my, w - 2 * mx, h - 2 * my), bgd, fgd, 5, cv2.GC_INIT_WITH_RECT)
    keep = np.where((mask == cv2.GC_FGD) | (mask == cv2.GC_PR_FGD), 255, 0).astype(np.uint8)
    cv2.imwrite(os.path.join(work, "masks", "grabcut", name + ".mask.png"), keep)
rows = []
for name in names:
    truth = cv2.imread(os.path.join(work, "truth", name + ".png"), cv2.IMREAD_GRAYSCALE) >= 128
    for method in ("appear", "appear-flood", "grabcut"):
        path = os.path.join(work, "masks", method, name + ".mask.png")
        # A composite the method gave no mask for counts as an empty mask.
        found = (cv2.imread(path, cv2.IMREAD_GRAYSCALE) >= 128) if os.path.exists(path) \
            else np.zeros_like(truth)
        union = np.logical_or(found, truth).sum()
        rows.append({"composite": name, "set": name.rsplit("-", 1)[0], "method": method,
                     "iou": "%.4f" % (np.logical_and(found, truth).sum() / max(1, union)),
                     "kept_share": "%.4f" % found.mean(), "true_share": "%.4f" % truth.mean()})
with open(os.path.join(out, "background_iou.csv"), "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
def grey(mask):
    return cv2.cvtColor(mask, cv2.COLOR_GRAY2BGR)
for method in ("appear", "appear-flood", "grabcut"):
    for half in ("tune", "held-out"):
        got = sorted((float(r["iou"]), r["composite"], float(r["kept_share"]))
                     for r in rows if r["method"] == method and r["set"] == half)
        decile = got[: max(1, len(got) // 10)]
        # The worst decile as pictures: composite | true mask | the method's mask.
        for _, name, _ in decile:
            comp = cv2.imread(os.path.join(work, "comp", name + ".png"))
            truth = cv2.imread(os.path.join(work, "truth", name + ".png"), cv2.IMREAD_GRAYSCALE)
            path = os.path.join(work, "masks", method, name + ".mask.png")
            found = cv2.imread(path, cv2.IMREAD_GRAYSCALE) if os.path.exists(path) \
                else np.zeros_like(truth)
            pad = np.zeros((comp.shape[0], 4, 3), np.uint8)
            cv2.imwrite(os.path.join(out, "background_iou_worst", f"{method}-{name}.png"),
                        np.hstack([comp, pad, grey(truth), pad, grey(found)]))
        print("background iou, %s (%s, %d composites): median IoU %.3f, worst decile %.3f (mean "
              "of its %d), median share kept %.2f" % (
                  method, half, len(got), statistics.median(g[0] for g in got),
                  statistics.mean(g[0] for g in decile), len(decile),
                  statistics.median(g[2] for g in got)))
PY
