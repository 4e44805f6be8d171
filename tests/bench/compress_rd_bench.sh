#!/usr/bin/env bash
# Rate and distortion of `appear compress` beside what a user would keep instead (issue 16,
# point 2): .apc at a ladder of settings (its defaults among them), JPEG and WebP written by the
# stock oiiotool at several qualities, PNG for the lossless size, and raw 8-bit RGB. For each:
# bytes, bits per pixel, and the round trip's mean, 95th-percentile and largest CIEDE2000 against
# the original (`appear diff`). Then each image's JPEG and WebP at the file size nearest the .apc
# default's (matched size).
# Inputs: the samples' fruit photographs; a fruit manifold learnt from the even-numbered ones
# codes the odd-numbered ones (held out), each composited over a neutral grey at 512x512.
# Usage: compress_rd_bench.sh APPEAR OUT_DIR [COUNT]
# Writes OUT_DIR/compress_rd.csv (every coding), compress_rd_medians.csv, compress_matched.csv
# and the plots compress_rd.png and compress_rd_p95.png (median bits per pixel against the median
# mean and 95th-percentile CIEDE2000).
set -euo pipefail
appear=$1 out=$2 count=${3:-6}
dir=$(dirname "$(find "${APPEAR_SAMPLES:-$HOME/.cache/appear/samples}" -name apple_red.png | head -1)")
[[ -d "$dir" && "$dir" != "." ]] || { echo "compress rd bench: the fruit samples are not fetched, skipped"; exit 0; }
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
csv="$out/compress_rd.csv"
echo "image,coder,setting,bytes,bits_per_pixel,mean_de00,p95_de00,max_de00" >"$csv"
row() {  # image coder setting file decoded
  local bytes; bytes=$(stat -c %s "$4")
  "$appear" diff "$work/test/$1.png" "$5" --json | python3 -c "
import json, sys
d = json.load(sys.stdin)['delta_e00']
print('$1,$2,$3,$bytes,%.4f,%.4f,%.4f,%.4f' % ($bytes * 8 / (512 * 512), d['mean'], d['p95'], d['max']))" >>"$csv"
}
# The .apc ladder: lightness bits, t bits, residual bits (across/along), chroma step. "defaults"
# is what `appear compress` does with no options (L8 t8 r5/4 s2).
apc_settings=("L6 t6 r4/3 s2" "L7 t7 r4/3 s2" "defaults" "L8 t8 r5/4 s1" "L9 t9 r6/5 s2" "L10 t10 r7/6 s1")
for f in "$work"/test/*.png; do
  name=$(basename "$f" .png)
  printf '%s,raw RGB,8-bit,%d,24.0000,0,0,0\n' "$name" $((512 * 512 * 3)) >>"$csv"
  row "$name" "PNG" "lossless" "$f" "$f"
  for q in 50 70 80 90 95 98 100; do
    oiiotool "$f" --compression "jpeg:$q" -o "$work/$name.q$q.jpg"
    row "$name" "JPEG" "q$q" "$work/$name.q$q.jpg" "$work/$name.q$q.jpg"
    oiiotool "$f" --compression "webp:$q" -o "$work/$name.q$q.webp"
    oiiotool "$work/$name.q$q.webp" -o "$work/$name.q$q.webp.png"
    row "$name" "WebP" "q$q" "$work/$name.q$q.webp" "$work/$name.q$q.webp.png"
  done
  for s in "${apc_settings[@]}"; do
    opts=()
    if [[ "$s" != defaults ]]; then
      read -r l t r c <<<"$s"
      opts=(--lightness-bits "${l#L}" --t-bits "${t#t}" --residual-bits "$(tr / , <<<"${r#r}")" --chroma-step "${c#s}")
    fi
    "$appear" --quiet compress "$f" --class "$work/fruit.cmf" "${opts[@]}" -o "$work/$name.apc" >/dev/null
    "$appear" --quiet decompress "$work/$name.apc" -o "$work/$name.apc.png" >/dev/null
    row "$name" ".apc" "$s" "$work/$name.apc" "$work/$name.apc.png"
  done
done
python3 - "$out" <<'PY'
import csv, os, statistics, subprocess, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "compress_rd.csv"))))
images = sorted({r["image"] for r in rows})
med = lambda rs, k: statistics.median(float(r[k]) for r in rs)
keys = list(dict.fromkeys((r["coder"], r["setting"]) for r in rows))
with open(os.path.join(out, "compress_rd_medians.csv"), "w") as f:
    f.write("coder,setting,bits_per_pixel,mean_de00,p95_de00,max_de00\n")
    print("compress rd: medians over %d held-out photographs, 512x512" % len(images))
    for c, s in keys:
        rs = [r for r in rows if (r["coder"], r["setting"]) == (c, s)]
        v = [med(rs, k) for k in ("bits_per_pixel", "mean_de00", "p95_de00", "max_de00")]
        f.write("%s,%s,%.4f,%.4f,%.4f,%.4f\n" % (c, s, *v))
        print("  %-5s %-16s %6.2f bpp  dE00 mean %.2f  p95 %.2f  max %.2f" % (c, s, *v))
# Matched size: per image, the JPEG and WebP quality whose file is nearest the .apc default's.
with open(os.path.join(out, "compress_matched.csv"), "w") as f:
    f.write("image,coder,setting,bits_per_pixel,mean_de00,max_de00\n")
    for im in images:
        apc = next(r for r in rows if r["image"] == im and r["setting"] == "defaults")
        picks = [apc]
        for c in ("JPEG", "WebP"):
            cands = [r for r in rows if r["image"] == im and r["coder"] == c]
            picks.append(min(cands, key=lambda r: abs(float(r["bytes"]) - float(apc["bytes"]))))
        for r in picks:
            f.write("%s,%s,%s,%s,%s,%s\n" % (im, r["coder"], r["setting"], r["bits_per_pixel"], r["mean_de00"], r["max_de00"]))
m = list(csv.DictReader(open(os.path.join(out, "compress_matched.csv"))))
print("compress rd: at the .apc default's file size (medians; nearest JPEG/WebP quality per image)")
for c in (".apc", "JPEG", "WebP"):
    rs = [r for r in m if r["coder"] == c]
    print("  %-5s %6.2f bpp  dE00 mean %.2f  max %.2f" % (c, med(rs, "bits_per_pixel"), med(rs, "mean_de00"), med(rs, "max_de00")))
# The plot: median bits per pixel against median mean CIEDE2000, one line per coder (each a
# block of the data file, in order of rate).
base = os.path.join(out, "compress_rd")
coders = [("JPEG", "#1f77b4"), ("WebP", "#2ca02c"), (".apc", "#d62728"), ("PNG", "#000000")]
with open(base + ".dat", "w") as f:
    for c, _ in coders:
        rs = [(c2, s) for c2, s in keys if c2 == c]
        pts = []
        for _, s in rs:
            sel = [r for r in rows if (r["coder"], r["setting"]) == (c, s)]
            pts.append((med(sel, "bits_per_pixel"), med(sel, "mean_de00"), med(sel, "p95_de00"), s))
        for p in sorted(pts):
            f.write('%.4f %.4f %.4f "%s"\n' % p)
        f.write("\n\n")
def plot(name, column, what):
    gp = ["set terminal pngcairo size 900,560 noenhanced font 'sans,11'", f"set output '{name}.png'",
          f"set title 'Rate and distortion on {len(images)} held-out fruit photographs, 512x512 (medians)'",
          "set xlabel 'bits per pixel on disk'", f"set ylabel '{what} CIEDE2000 of the round trip'",
          "set logscale x", "set grid", "set key top right"]
    plots = []
    for i, (c, colour) in enumerate(coders):
        style = "points pt 9 ps 2" if c == "PNG" else "linespoints pt 7 lw 2"
        plots.append(f"'{base}.dat' index {i} using 1:{column} with {style} lc rgb '{colour}' title '{c}'")
        plots.append(f"'' index {i} using 1:{column}:4 with labels offset 0,0.8 font ',8' tc rgb '{colour}' notitle")
    gp.append("plot " + ", ".join(plots))
    subprocess.run(["gnuplot"], input="\n".join(gp) + "\n", text=True, check=True)
    print(f"compress rd: {name}.png")
if subprocess.run(["sh", "-c", "command -v gnuplot"], capture_output=True).returncode == 0:
    plot(base, 2, "mean")
    plot(base + "_p95", 3, "95th-percentile")
PY
